// handexo snapshot RUN_DIR... --out x.png [--time T[,T...] | --frame K[,K...]] [--camera NAME]
//     [--size WxH] [--colormap NAME] [--quantity NAME] [--background COLOUR] [--no-labels]
// handexo snapshot RUN_DIR --frames A:B:STEP --out DIR [--fps F]
// Pictures of runs by headless Chromium: one image (several times in a strip; several runs as
// rows), or one image a frame into a folder and an MP4 when ffmpeg is installed.

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "Commands.h"
#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"
#include "handexo/viewer/Snapshot.h"
#include "handexo/viewer/ViewerData.h"
#include "handexo/viewer/ViewerPage.h"

namespace handexo::cli {

namespace {

std::vector<double> numberList(const std::string& text, const std::string& what) {
    std::vector<double> values;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !std::isfinite(v))
            throw InputError(what + " '" + text + "': expected numbers separated by commas");
        values.push_back(v);
    }
    if (values.empty()) throw InputError(what + ": expected one or more values");
    return values;
}

void parseSize(const std::string& text, SnapshotView& view) {
    int w = 0, h = 0;
    char x = 0, rest = 0;
    std::istringstream in(text);
    if (!(in >> w >> x >> h) || x != 'x' || (in >> rest) || w < 16 || h < 16 || w > 8192 ||
        h > 8192)
        throw InputError("--size '" + text + "': expected WIDTHxHEIGHT in pixels (16 to 8192)");
    view.width = w;
    view.height = h;
}

// the page's report without its images, to `path` ("": none)
void writeReport(nlohmann::json report, const std::string& path) {
    if (path.empty()) return;
    report.erase("images");
    writeFileAtomically(path, report.dump(2) + "\n");
}

}  // namespace

void addSnapshotCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "snapshot", "pictures of runs by headless Chromium (PNG; a frame sequence and an MP4)");
    struct Options {
        std::vector<std::string> sources, labels, titles;
        std::string out, times, frame, frames, size = "1200x800", report, range;
        SnapshotView view;
        bool noLabels = false, quiet = false;
        double fps = 0;
    };
    auto o = std::make_shared<Options>();
    cmd->add_option("SOURCE", o->sources,
                    "run folders (from handexo run) or model files; several: one row each")
        ->required();
    cmd->add_option("--out", o->out, "the PNG (with --frames: a folder)")->required();
    cmd->add_option("--time", o->times,
                    "times in s, comma-separated (a strip), each the nearest frame");
    cmd->add_option("--frame", o->frame, "frame indices, comma-separated (instead of --time)");
    cmd->add_option("--frames", o->frames,
                    "FIRST:LAST:STEP: one PNG a frame into the --out folder (+ frames.mp4 with "
                    "ffmpeg)");
    cmd->add_option("--camera", o->view.camera, "fig2b, fig12, top or side")
        ->check(CLI::IsMember({"fig2b", "fig12", "top", "side"}));
    cmd->add_option("--size", o->size, "WIDTHxHEIGHT of the picture in pixels");
    cmd->add_option("--colormap", o->view.colormap, "classic, modern or viridis")
        ->check(CLI::IsMember({"classic", "modern", "viridis"}));
    cmd->add_option("--quantity", o->view.quantity,
                    "the muscles' colour: activation, force, normalized_force or none")
        ->check(CLI::IsMember({"activation", "force", "normalized_force", "none"}));
    cmd->add_option("--background", o->view.background, "a CSS colour (white, black, #223344)");
    cmd->add_option("--range", o->range,
                    "MIN,MAX: the colour bar's ends (default: 0,1 for activation, the runs' "
                    "largest force for force)");
    cmd->add_option("--label", o->labels, "each run's name in the picture (default: its folder)");
    cmd->add_option("--title", o->titles, "each column's title (default: its time)");
    cmd->add_option("--fps", o->fps, "frames per second of the MP4 (default: real time, <= 60)");
    cmd->add_option("--report", o->report,
                    "also write what the page drew (JSON: object counts, where each muscle's "
                    "midpoint is in the first image and whether it is seen, WebGL, load time)");
    cmd->add_flag("--no-labels", o->noLabels, "no time, angles, labels or colour bar");
    cmd->add_flag("--quiet", o->quiet, "print nothing");
    cmd->callback([o] {
        parseSize(o->size, o->view);
        if (!o->range.empty()) {
            o->view.range = numberList(o->range, "--range");
            if (o->view.range.size() != 2 || !(o->view.range[0] < o->view.range[1]))
                throw InputError("--range '" + o->range + "': expected MIN,MAX with MIN < MAX");
        }
        o->view.labels = !o->noLabels;
        if (int(!o->times.empty()) + int(!o->frame.empty()) + int(!o->frames.empty()) > 1)
            throw InputError("give one of --time, --frame and --frames");
        if (!o->frames.empty() && o->sources.size() > 1)
            throw InputError("--frames draws one run: give one RUN_DIR");
        // what is missing, before any work
        requireViewerTemplate();
        requireChromium();
        const nlohmann::json data = makeViewerData(o->sources, o->labels, registry());
        const TemporaryPage page(data);
        if (!o->frames.empty()) {
            const auto& time = data["runs"][0]["time"];
            const int count = int(time.size());
            const double interval =
                count > 1 ? time[1].get<double>() - time[0].get<double>() : 0.001;
            const std::vector<int> frames = parseFrameRange(o->frames, count, "--frames");
            nlohmann::json report;
            const auto files = snapshotSequence(page.path(), 0, frames, interval, o->view, o->out,
                                                o->fps, &report);
            writeReport(report, o->report);
            if (!o->quiet)
                std::cerr << "wrote " << files.size() << " files into " << o->out << "\n";
            return;
        }
        std::vector<int> rows;
        for (std::size_t r = 0; r < o->sources.size(); ++r) rows.push_back(int(r));
        const bool byFrame = !o->frame.empty();
        std::vector<double> columns = byFrame            ? numberList(o->frame, "--frame")
                                      : o->times.empty() ? std::vector<double>{0.0}
                                                         : numberList(o->times, "--time");
        if (byFrame)
            for (double f : columns)
                if (f != std::floor(f) || f < 0)
                    throw InputError("--frame '" + o->frame + "': expected frame indices");
        SnapshotView view = o->view;
        view.titles = o->titles;
        writeReport(snapshotGrid(page.path(), rows, columns, byFrame, view, o->out), o->report);
        if (!o->quiet) std::cerr << "wrote " << o->out << "\n";
    });
}

}  // namespace handexo::cli
