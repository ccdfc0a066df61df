#include "StudySummary.h"

#include <algorithm>
#include <cmath>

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

nlohmann::json summarizeRun(const Table& table, const StudySummaryInputs& in) {
    nlohmann::json s;
    auto peakAbs = [&](const std::string& column) {
        double peak = 0;
        for (double v : table.column(column))
            if (std::isfinite(v)) peak = std::max(peak, std::abs(v));
        return peak;
    };
    s["peak_ring_force_z"] = peakAbs("ring_force_z");
    // signed peaks: +z is the finger pushing the ring into flexion, -z pulling it into extension
    double flexion = 0, extension = 0;
    for (double v : table.column("ring_force_z")) {
        if (!std::isfinite(v)) continue;
        flexion = std::max(flexion, v);
        extension = std::max(extension, -v);
    }
    s["peak_ring_force_z_flexion"] = flexion;
    s["peak_ring_force_z_extension"] = extension;
    // by phase of the motion: closing while the driven joint flexes, opening while it extends
    if (!in.drivenSpeedColumn.empty() && table.find(in.drivenSpeedColumn) >= 0) {
        const auto& speed = table.column(in.drivenSpeedColumn);
        const auto& fz = table.column("ring_force_z");
        double closing = 0, opening = 0;
        for (std::size_t r = 0; r < fz.size(); ++r) {
            if (!std::isfinite(fz[r])) continue;
            double& peak = speed[r] >= 0 ? closing : opening;
            peak = std::max(peak, std::abs(fz[r]));
        }
        s["peak_ring_force_z_closing"] = closing;
        s["peak_ring_force_z_opening"] = opening;
        // what the motor does while the finger closes: + drives flexion (assists), - resists
        const auto& torque = table.column("motor_torque");
        double sum = 0;
        int n = 0;
        for (std::size_t r = 0; r < torque.size(); ++r)
            if (speed[r] > 0 && std::isfinite(torque[r])) {
                sum += torque[r];
                ++n;
            }
        s["mean_motor_torque_closing"] = n ? sum / n : 0.0;
    }
    s["peak_motor_angle_deg"] = peakAbs("motor_angle") * 180 / M_PI;
    s["peak_motor_torque"] = peakAbs("motor_torque");
    // time means of the group means (columns looked up once)
    std::vector<const std::vector<double>*> activations;
    for (const auto& m : in.muscles) activations.push_back(&table.column("activation_" + m));
    double flexors = 0, extensors = 0;
    const std::size_t rows = table.rowCount();
    for (std::size_t r = 0; r < rows; ++r) {
        double f = 0, e = 0;
        int nf = 0, ne = 0;
        for (std::size_t i = 0; i < activations.size(); ++i) {
            const double a = (*activations[i])[r];
            if (!std::isfinite(a)) continue;
            if (in.flexor[i]) {
                f += a;
                ++nf;
            } else {
                e += a;
                ++ne;
            }
        }
        flexors += nf ? f / nf : 0;
        extensors += ne ? e / ne : 0;
    }
    s["mean_activation_flexors"] = rows ? flexors / rows : 0.0;
    s["mean_activation_extensors"] = rows ? extensors / rows : 0.0;
    const double index =
        oscillationIndex(table.column("time"), table.column("ring_force_z"), in.oscillationWindow);
    s["oscillation_index"] = index;
    s["oscillating"] = index > in.oscillationThreshold;
    s["load_sharing_failures"] = in.failures;
    s["frames"] = rows;
    s["wall_time_s"] = in.wallTime;
    return s;
}

}  // namespace handexo
