// Fuzz target: a session file through the entry point of `handexo process`: read it (as if it
// sat beside the shipped session's recordings), read the device and EMG files it names and run
// the paper's pipeline on them (everything but writing the files).

#include "FuzzSupport.h"
#include "handexo/signal/SessionData.h"
#include "handexo/signal/SessionOutput.h"
#include "handexo/signal/SessionPipeline.h"
#include "handexo/signal/SessionSettings.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string xml(reinterpret_cast<const char*>(data), size);
    handexo::fuzz::expectCleanEnd([&] {
        namespace s = handexo::signal;
        const s::SessionSettings settings = s::sessionSettings(s::readSessionString(
            xml, HANDEXO_MODELS_DIR "/sessions/passive_40bpm/fuzz_session.xml"));
        const s::DeviceData device = s::readDeviceData(settings);
        const s::EmgData emg = s::readEmgData(settings);
        const s::ProcessedSession session = s::processSession(device, emg, settings);
        s::checkProcessedSession(session);
    });
    return 0;
}
