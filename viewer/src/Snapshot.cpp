#include "handexo/viewer/Snapshot.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ChildProcess.h"
#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"
#include "handexo/viewer/ViewerPage.h"

namespace handexo {

namespace {

namespace fs = std::filesystem;

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// `text` with every byte but letters, digits and those of `keep` percent-encoded
std::string percentEncoded(const std::string& text, const std::string& keep) {
    static const char* hex = "0123456789ABCDEF";
    std::string e;
    for (unsigned char c : text) {
        if (std::isalnum(c) || keep.find(char(c)) != std::string::npos) {
            e += char(c);
        } else {
            e += '%';
            e += hex[c >> 4];
            e += hex[c & 15];
        }
    }
    return e;
}

// a file URL for an absolute path
std::string fileUrl(const std::string& path) {
    return "file://" + percentEncoded(fs::absolute(path).lexically_normal().string(), "/-._~");
}

// a fresh folder of our own under the system's temporary folder, removed with this
struct ScratchDir {
    fs::path path;
    explicit ScratchDir(const std::string& prefix) {
        std::string t = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
        if (!mkdtemp(t.data())) throw std::runtime_error("cannot make a temporary folder " + t);
        path = t;
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
};

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i) s += (i ? separator : "") + items[i];
    return s;
}

std::string number(double x) {
    std::ostringstream s;
    s.precision(12);
    s << x;
    return s.str();
}

void writePng(const std::string& dataUrl, const std::string& path) {
    const auto parent = fs::path(path).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
    writeFileAtomically(path, decodePngDataUrl(dataUrl));
}

}  // namespace

struct TemporaryPage::Folder : ScratchDir {
    Folder() : ScratchDir("handexo-page") {}
};

TemporaryPage::TemporaryPage(const nlohmann::json& data) : m_folder(std::make_unique<Folder>()) {
    m_path = (m_folder->path / "view.html").string();
    writeViewerPage(data, m_path);
}

TemporaryPage::~TemporaryPage() = default;

std::string findChromium() {
    if (const char* env = std::getenv("HANDEXO_CHROMIUM"); env && *env)
        return detail::findOnPath(env);
    for (const char* name : {"chromium", "chromium-browser", "google-chrome"})
        if (std::string p = detail::findOnPath(name); !p.empty()) return p;
    return "";
}

std::string requireChromium() {
    const std::string chromium = findChromium();
    if (chromium.empty())
        throw InputError(
            "headless Chromium is not installed, and handexo draws its pictures with it: install "
            "it (apt-get install chromium) or set HANDEXO_CHROMIUM to a Chromium or Chrome "
            "program");
    return chromium;
}

std::string decodePngDataUrl(const std::string& url) {
    const std::string prefix = "data:image/png;base64,";
    if (url.compare(0, prefix.size(), prefix) != 0)
        throw InputError("the page returned no PNG image (got '" + url.substr(0, 40) + "')");
    std::string bytes;
    bytes.reserve(url.size() * 3 / 4);
    unsigned buffer = 0;
    int bits = 0;
    for (std::size_t i = prefix.size(); i < url.size(); ++i) {
        const char c = url[i];
        int v;
        if (c >= 'A' && c <= 'Z')
            v = c - 'A';
        else if (c >= 'a' && c <= 'z')
            v = c - 'a' + 26;
        else if (c >= '0' && c <= '9')
            v = c - '0' + 52;
        else if (c == '+')
            v = 62;
        else if (c == '/')
            v = 63;
        else if (c == '=')
            break;
        else
            throw InputError("the page's PNG is not valid base64");
        buffer = (buffer << 6) | unsigned(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            bytes += char((buffer >> bits) & 0xFF);
        }
    }
    if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0)
        throw InputError("the page's image is not a PNG");
    return bytes;
}

nlohmann::json capturePage(const std::string& pagePath, const std::string& parameters, int width,
                           int height) {
    const std::string chromium = requireChromium();
    if (!fs::exists(pagePath)) throw InputError(pagePath + ": no such page");
    const ScratchDir scratch("handexo-chromium");
    const std::string out = (scratch.path / "dom.html").string(),
                      err = (scratch.path / "chromium.log").string();
    const std::vector<std::string> argv = {
        chromium,
        "--headless=new",
        "--no-sandbox",  // as root Chromium refuses to start without it
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--hide-scrollbars",
        "--mute-audio",
        "--no-first-run",
        "--no-default-browser-check",
        "--disable-extensions",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--user-data-dir=" + (scratch.path / "profile").string(),
        "--window-size=" + std::to_string(width) + "," + std::to_string(height),
        "--dump-dom",
        fileUrl(pagePath) + "?" + parameters};
    // start-up takes about 5 s here; rendering and encoding well under 1 s an image
    const detail::ChildResult r = detail::runChild(argv, out, err, 120);
    auto log = [&] {
        std::string text = readText(err);
        if (text.size() > 2000) text = "..." + text.substr(text.size() - 2000);
        return text;
    };
    if (r.timedOut) throw InputError("Chromium did not finish in 120 s: " + log());
    if (r.exitCode != 0)
        throw InputError("Chromium failed (exit " + std::to_string(r.exitCode) + "): " + log());
    const std::string dom = readText(out);
    // the element the page appends last (the page's script names it too, but not so)
    const std::string tag = "id=\"handexo-capture\">";
    const std::size_t at = dom.rfind(tag);
    const std::size_t begin = at == std::string::npos ? at : at + tag.size() - 1;
    const std::size_t end = begin == std::string::npos ? begin : dom.find("</script>", begin);
    if (end == std::string::npos)
        throw InputError(pagePath +
                         ": the page reported nothing (is it a handexo viewer page?): " + log());
    nlohmann::json report;
    try {
        report = nlohmann::json::parse(dom.substr(begin + 1, end - begin - 1));
    } catch (const nlohmann::json::exception& e) {
        throw InputError(pagePath + ": the page's report is not JSON: " + e.what());
    }
    if (report.contains("error"))
        throw InputError(pagePath + ": the page failed: " + report["error"].get<std::string>());
    return report;
}

std::string viewParameters(const SnapshotView& v) {
    // a value percent-encoded but for what a query value may hold as it is
    auto encoded = [](const std::string& text) { return percentEncoded(text, "-._~,"); };
    std::string titles;
    for (std::size_t i = 0; i < v.titles.size(); ++i) titles += (i ? "|" : "") + v.titles[i];
    return "camera=" + encoded(v.camera) + "&colormap=" + encoded(v.colormap) +
           "&quantity=" + encoded(v.quantity) + "&background=" + encoded(v.background) +
           "&size=" + std::to_string(v.width) + "x" + std::to_string(v.height) +
           "&labels=" + (v.labels ? "1" : "0") + "&controls=0" +
           (titles.empty() ? "" : "&titles=" + encoded(titles)) +
           (v.range.size() == 2 ? "&range=" + number(v.range[0]) + "," + number(v.range[1]) : "");
}

nlohmann::json snapshotGrid(const std::string& pagePath, const std::vector<int>& rows,
                            const std::vector<double>& times, bool byFrame,
                            const SnapshotView& view, const std::string& out) {
    std::vector<std::string> r, c;
    for (int row : rows) r.push_back(std::to_string(row));
    for (double t : times) c.push_back(byFrame ? std::to_string(int(t)) : number(t));
    const std::string parameters = "capture=grid&runs=" + joined(r, ",") +
                                   (byFrame ? "&frames=" : "&times=") + joined(c, ",") + "&" +
                                   viewParameters(view);
    nlohmann::json report = capturePage(pagePath, parameters, view.width, view.height);
    if (!report.contains("images") || report["images"].size() != 1)
        throw InputError(pagePath + ": the page drew no grid image");
    writePng(report["images"][0].get<std::string>(), out);
    return report;
}

std::vector<std::string> snapshotSequence(const std::string& pagePath, int run,
                                          const std::vector<int>& frames, double frameInterval,
                                          const SnapshotView& view, const std::string& folder,
                                          double fps, nlohmann::json* firstReport) {
    std::vector<std::string> written;
    fs::create_directories(folder);
    for (std::size_t start = 0; start < frames.size(); start += kFramesPerChromium) {
        const std::size_t stop = std::min(frames.size(), start + kFramesPerChromium);
        std::vector<std::string> list;
        for (std::size_t k = start; k < stop; ++k) list.push_back(std::to_string(frames[k]));
        const nlohmann::json report =
            capturePage(pagePath,
                        "capture=sequence&runs=" + std::to_string(run) +
                            "&frames=" + joined(list, ",") + "&" + viewParameters(view),
                        view.width, view.height);
        if (!report.contains("images") || report["images"].size() != stop - start)
            throw InputError(
                pagePath + ": the page drew " +
                std::to_string(report.value("images", nlohmann::json::array()).size()) + " of " +
                std::to_string(stop - start) + " frames");
        if (firstReport && start == 0) *firstReport = report;
        for (std::size_t k = start; k < stop; ++k) {
            char name[32];
            std::snprintf(name, sizeof name, "frame_%05d.png", frames[k]);
            const std::string path = (fs::path(folder) / name).string();
            writePng(report["images"][k - start].get<std::string>(), path);
            written.push_back(path);
        }
    }
    const std::string ffmpeg = detail::findOnPath("ffmpeg");
    if (ffmpeg.empty() || frames.size() < 2) return written;
    // real time: one image per (step x frame interval) of simulated time, at most 60 a second
    const int step = std::max(1, frames[1] - frames[0]);
    const double rate = fps > 0 ? fps : std::min(60.0, 1.0 / (step * frameInterval));
    const std::string mp4 = (fs::path(folder) / "frames.mp4").string();
    const detail::ChildResult r = detail::runChild(
        {ffmpeg, "-y", "-loglevel", "error", "-framerate", number(rate), "-pattern_type", "glob",
         "-i", (fs::path(folder) / "frame_*.png").string(), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
         "-c:v", "libx264", "-pix_fmt", "yuv420p", mp4},
        "", (fs::path(folder) / "ffmpeg.log").string(), 600);
    if (r.exitCode != 0)
        throw InputError("ffmpeg could not make " + mp4 + " (see " + folder + "/ffmpeg.log)");
    fs::remove(fs::path(folder) / "ffmpeg.log");
    written.push_back(mp4);
    return written;
}

std::vector<int> parseFrameRange(const std::string& text, int count, const std::string& what) {
    std::vector<long> parts;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, ':');) {
        char* end = nullptr;
        const long v = std::strtol(part.c_str(), &end, 10);
        if (part.empty() || *end != '\0')
            throw InputError(what + " '" + text + "': expected FIRST:LAST:STEP frame indices");
        parts.push_back(v);
    }
    if (parts.empty() || parts.size() > 3)
        throw InputError(what + " '" + text + "': expected FIRST:LAST:STEP frame indices");
    const long first = parts[0], last = parts.size() > 1 ? parts[1] : parts[0],
               step = parts.size() > 2 ? parts[2] : 1;
    if (step <= 0 || first < 0 || last < first || last >= count)
        throw InputError(what + " '" + text + "': the run has frames 0 to " +
                         std::to_string(count - 1) + "; FIRST <= LAST and STEP > 0");
    std::vector<int> frames;
    for (long f = first; f <= last; f += step) frames.push_back(int(f));
    return frames;
}

}  // namespace handexo
