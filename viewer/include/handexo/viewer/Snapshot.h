#pragma once
/// \file
/// Pictures of viewer pages, rendered by headless Chromium (WebGL on SwiftShader, no display,
/// no GPU): one frame, a grid of frames (runs as rows, times as columns, one colour bar), or a
/// sequence of frames into a folder (and an MP4 when ffmpeg is installed).
///
/// \par How
/// The page is opened from file:// with `capture=` parameters; it renders every requested image
/// synchronously while it loads (the same input gives byte-identical PNGs) and leaves them, with
/// what it drew, in a `<script type="application/json" id="handexo-capture">` element, which
/// `chromium --dump-dom` prints. One Chromium start (about 5 s here) renders up to
/// kFramesPerChromium images, so a sequence of 151 frames costs four starts, not 151.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace handexo {

/// What to draw and how.
struct SnapshotView {
    std::string camera = "fig12";         ///< fig2b | fig12 | top | side
    std::string colormap = "classic";     ///< classic | modern | viridis
    std::string quantity = "activation";  ///< activation | force | normalized_force | none
    std::string background = "white";     ///< a CSS colour
    int width = 1200, height = 800;       ///< pixels of one image (a grid: of the whole grid)
    bool labels = true;                   ///< time, motor angle, run labels, colour bar
    std::vector<std::string> titles;      ///< a grid's column titles (default: their times)
    /// the colour bar's ends (min < max), in the quantity's unit; empty: the data's
    std::vector<double> range;
};

/// A viewer page for `data` written to a fresh temporary file, removed when this goes.
class TemporaryPage {
public:
    explicit TemporaryPage(const nlohmann::json& data);
    ~TemporaryPage();
    TemporaryPage(const TemporaryPage&) = delete;
    TemporaryPage& operator=(const TemporaryPage&) = delete;
    const std::string& path() const { return m_path; }

private:
    struct Folder;
    std::unique_ptr<Folder> m_folder;
    std::string m_path;
};

/// Images a sequence renders per Chromium start.
constexpr int kFramesPerChromium = 50;

/// The Chromium command (HANDEXO_CHROMIUM, else chromium, chromium-browser or google-chrome on
/// PATH), or "" when none is installed.
std::string findChromium();
/// findChromium(), or an InputError saying what to install.
std::string requireChromium();

/// The page's own report of one capture: what it drew ("images": PNG data URLs, "probes": where
/// each muscle's midpoint landed in the first image and whether it is visible, "counts": the
/// objects of the scene, "webgl": the renderer), as the page wrote it. Runs Chromium on
/// `pagePath` with `parameters` (URL parameters, "a=1&b=2"). Throws InputError when Chromium is
/// missing, fails, times out or the page reports an error.
nlohmann::json capturePage(const std::string& pagePath, const std::string& parameters, int width,
                           int height);

/// The URL parameters of `view` (camera, colour map, quantity, background, size, labels).
std::string viewParameters(const SnapshotView& view);

/// One image: the frames of `rows` x `columns` (`times` in s, each the nearest frame; or frame
/// indices when `byFrame`) of the page's runs `rows` (indices), into the PNG `out`.
/// Returns the page's report (capturePage).
nlohmann::json snapshotGrid(const std::string& pagePath, const std::vector<int>& rows,
                            const std::vector<double>& times, bool byFrame,
                            const SnapshotView& view, const std::string& out);

/// One PNG a frame of run `run`, `folder`/frame_NNNNN.png (the frame's index), for `frames`;
/// then `folder`/frames.mp4 at `fps` when ffmpeg is installed (fps <= 0: real time, at most 60).
/// Returns the files written; `report` (if given) gets the page's report of the first images.
std::vector<std::string> snapshotSequence(const std::string& pagePath, int run,
                                          const std::vector<int>& frames, double frameInterval,
                                          const SnapshotView& view, const std::string& folder,
                                          double fps = 0, nlohmann::json* report = nullptr);

/// Frames "a:b:step" (b included when on the step) or "a:b" (step 1) or a single "a", checked
/// against `count` frames; InputError naming `what` otherwise.
std::vector<int> parseFrameRange(const std::string& text, int count, const std::string& what);

/// The bytes of a `data:image/png;base64,...` URL; InputError when it is not one.
std::string decodePngDataUrl(const std::string& url);

}  // namespace handexo
