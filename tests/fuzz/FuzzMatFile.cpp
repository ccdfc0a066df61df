// Fuzz target: the MATLAB .mat reader (MatFileCheck, then matio) through readRecording. A file
// it accepts must give columns of equal length with every number read from the file: the
// harness reads each column's values (so AddressSanitizer sees any read past matio's buffers).

#include <cmath>

#include "FuzzSupport.h"
#include "handexo/signal/Recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = handexo::fuzz::scratch() / "input.mat";
    handexo::fuzz::writeInput(path, data, size);
    handexo::fuzz::expectCleanEnd([&] {
        const handexo::signal::Recording r = handexo::signal::readRecording(path.string());
        double sum = 0;
        for (std::size_t c = 0; c < r.table.columnCount(); ++c)
            for (double x : r.table.column(c)) sum += std::isfinite(x) ? x : 0;
        volatile double keep = sum;
        (void)keep;
    });
    return 0;
}
