#include "handexo/studies/MotionPhases.h"

namespace handexo {

std::size_t motionStop(const std::vector<double>& speed) {
    std::size_t last = speed.size();
    while (last > 0 && speed[last - 1] == 0) --last;
    return last == 0 ? speed.size() : last;  // never moved: no stop
}

const char* motionPhaseOf(const std::vector<double>& speed, std::size_t frame, std::size_t stop) {
    if (frame >= stop) return "after_stop";
    return speed[frame] >= 0 ? "closing" : "opening";
}

std::vector<MotionPhase> motionPhases(const std::vector<double>& time,
                                      const std::vector<double>& speed) {
    std::vector<MotionPhase> phases;
    const std::size_t stop = motionStop(speed);
    for (std::size_t r = 0; r < time.size() && r < speed.size(); ++r) {
        const char* name = motionPhaseOf(speed, r, stop);
        if (phases.empty() || phases.back().name != name) {
            if (!phases.empty()) phases.back().end = time[r];
            phases.push_back({name, time[r], time[r]});
        }
    }
    if (!phases.empty()) phases.back().end = time[std::min(time.size(), speed.size()) - 1];
    return phases;
}

}  // namespace handexo
