// Fuzz target: the CSV and OpenSim .sto readers (the first byte picks the format: odd is .sto),
// through readRecording as `handexo process` and `compare` read their files.

#include "FuzzSupport.h"
#include "handexo/signal/Recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool sto = size > 0 && (data[0] & 1);
    const auto path = handexo::fuzz::scratch() / (sto ? "input.sto" : "input.csv");
    handexo::fuzz::writeInput(path, data, size);
    handexo::fuzz::expectCleanEnd([&] {
        const handexo::signal::Recording r = handexo::signal::readRecording(path.string());
        // every row the reader kept has its line
        if (r.rowLines.size() != r.table.rowCount()) {
            std::fprintf(stderr, "fuzz finding: %zu rows but %zu row lines\n", r.table.rowCount(),
                         r.rowLines.size());
            std::abort();
        }
    });
    return 0;
}
