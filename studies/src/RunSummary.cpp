#include "RunSummary.h"

#include <algorithm>
#include <cmath>

#include "handexo/controllers/Controller.h"
#include "handexo/studies/MotionPhases.h"
#include "handexo/studies/StudySettings.h"

namespace handexo {

double oscillationIndex(const std::vector<double>& time, const std::vector<double>& x,
                        double window) {
    const std::size_t n = x.size();
    if (n < 3) return 0;
    // prefix sums for the centred moving average (shrinking at the ends)
    std::vector<double> prefix(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i];
    const double dt = (time.back() - time.front()) / double(n - 1);
    const std::size_t half = std::max<std::size_t>(1, std::size_t(std::lround(0.5 * window / dt)));
    double residual = 0, total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t lo = i >= half ? i - half : 0, hi = std::min(n, i + half + 1);
        const double mean = (prefix[hi] - prefix[lo]) / double(hi - lo);
        residual += (x[i] - mean) * (x[i] - mean);
        total += x[i] * x[i];
    }
    return total > 0 ? std::sqrt(residual / total) : 0.0;
}

nlohmann::json summarizeSamples(const RunSamples& in, double window, double threshold) {
    nlohmann::json s;
    auto peakAbs = [](const std::vector<double>& x) {
        double peak = 0;
        for (double v : x)
            if (std::isfinite(v)) peak = std::max(peak, std::abs(v));
        return peak;
    };
    s["peak_ring_force_z"] = peakAbs(in.ringForceZ);
    // signed peaks: +z is the finger pushing the ring into flexion, -z pulling it into extension
    double flexion = 0, extension = 0;
    for (double v : in.ringForceZ) {
        if (!std::isfinite(v)) continue;
        flexion = std::max(flexion, v);
        extension = std::max(extension, -v);
    }
    s["peak_ring_force_z_flexion"] = flexion;
    s["peak_ring_force_z_extension"] = extension;
    // by phase of the motion (MotionPhases.h; no frame is after the stop when the run ends as
    // the motion does)
    const std::size_t stop = motionStop(in.motionSpeed);
    double closing = 0, opening = 0, after = 0;
    for (std::size_t r = 0; r < in.ringForceZ.size(); ++r) {
        const double fz = in.ringForceZ[r];
        if (!std::isfinite(fz)) continue;
        const std::string phase = motionPhaseOf(in.motionSpeed, r, stop);
        double& peak = phase == "after_stop" ? after : phase == "closing" ? closing : opening;
        peak = std::max(peak, std::abs(fz));
    }
    s["peak_ring_force_z_closing"] = closing;
    s["peak_ring_force_z_opening"] = opening;
    s["peak_ring_force_z_after_stop"] = after;
    // what the motor does while the finger closes: + drives flexion (assists), - resists
    double sum = 0;
    int n = 0;
    for (std::size_t r = 0; r < in.motorTorque.size(); ++r)
        if (in.motionSpeed[r] > 0 && std::isfinite(in.motorTorque[r])) {
            sum += in.motorTorque[r];
            ++n;
        }
    s["mean_motor_torque_closing"] = n ? sum / n : 0.0;
    s["peak_motor_angle_deg"] = peakAbs(in.motorAngle) * 180 / M_PI;
    s["peak_motor_torque"] = peakAbs(in.motorTorque);
    const double index = oscillationIndex(in.time, in.ringForceZ, window);
    s["oscillation_index"] = index;
    s["oscillating"] = index > threshold;
    s["frames"] = in.time.size();
    return s;
}

void RunSummary::start(const StudyContext& study, const SimTK::State&) {
    const ControllerFields& f = study.controller().fields();
    m_force = study.output(f.load_cell + ".force", name());
    m_torque = study.output(f.motor + ".torque", name());
    m_angle = study.output(f.motor + ".angle", name());
    m_speed = study.output(study.motionCoordinate() + ".speed", name());
    m_window = study.settings().oscillation_window;
    m_threshold = study.settings().oscillation_threshold;
    m_samples = RunSamples();
}

void RunSummary::analyze(const FrameData& frame, double*) {
    const SimTK::State& s = *frame.state;
    double force[3], value;
    m_samples.time.push_back(s.getTime());
    m_force.calc(s, force);
    m_samples.ringForceZ.push_back(force[2]);
    m_speed.calc(s, &value);
    m_samples.motionSpeed.push_back(value);
    m_torque.calc(s, &value);
    m_samples.motorTorque.push_back(value);
    m_angle.calc(s, &value);
    m_samples.motorAngle.push_back(value);
}

void RunSummary::finish(nlohmann::json& summary) {
    summary.update(summarizeSamples(m_samples, m_window, m_threshold));
}

}  // namespace handexo
