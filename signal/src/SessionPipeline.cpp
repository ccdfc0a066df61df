#include "handexo/signal/SessionPipeline.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "Format.h"
#include "handexo/signal/Butterworth.h"
#include "handexo/signal/Envelope.h"
#include "handexo/signal/Interpolation.h"
#include "handexo/signal/Peaks.h"
#include "handexo/signal/ResamplePoly.h"
#include "handexo/signal/ZeroPhaseFilter.h"

namespace handexo::signal {

using detail::num;

namespace {

constexpr double kDeg = 180 / M_PI;

std::vector<double> zeroPhase(const TransferFunction& f, const std::vector<double>& x,
                              const ProcessingSpec& p, const std::string& what) {
    const int pad = p.padding == "scipy" ? scipyPadLength(f) : matlabPadLength(f);
    if (x.size() <= std::size_t(pad))
        throw InputError(p.where, ProcessingSpec::kTypeName, p.name,
                         what + " has " + std::to_string(x.size()) +
                             " samples; filtering needs more than " + std::to_string(pad));
    return filtfilt(f, x, pad);
}

bool whole(double x) {
    return std::abs(x - std::round(x)) < 1e-9 && x >= 1;
}

}  // namespace

std::vector<double> processPosition(const DeviceData& device, const std::vector<double>& grid,
                                    const ProcessingSpec& p) {
    const auto uniform = interpolateLinear(device.time, device.position, grid);
    return zeroPhase(butterHz(p.position_order, {p.position_cutoff}, p.rate, FilterType::LowPass),
                     uniform, p, "the motor position");
}

std::array<double, 3> forceBias(const DeviceData& device, const ProcessingSpec& p) {
    std::array<double, 3> bias{0, 0, 0};
    if (p.bias == "given") return {p.bias_x, p.bias_y, p.bias_z};
    if (p.bias == "none") return bias;
    const std::size_t n = p.bias_samples;
    if (device.time.size() < n)
        throw InputError(SourceLocation{device.file, 0}, "", "",
                         "has " + std::to_string(device.time.size()) +
                             " samples; the force bias needs the first bias_samples=" +
                             std::to_string(n) + " (or set Processing bias=given or none)");
    for (int k = 0; k < 3; ++k)
        bias[k] = std::accumulate(device.force[k].begin(), device.force[k].begin() + n, 0.0) / n;
    return bias;
}

std::vector<double> processForce(const DeviceData& device, int axis, double bias,
                                 const std::vector<double>& grid, const ProcessingSpec& p) {
    std::vector<double> f = device.force[axis];
    for (auto& v : f) v -= bias;
    const auto uniform = interpolateLinear(device.time, f, grid);
    return zeroPhase(butterHz(p.force_order, {p.force_cutoff}, p.rate, FilterType::LowPass),
                     uniform, p, "the force");
}

std::vector<double> emgEnvelope(const std::vector<double>& x, double emgRate,
                                const ProcessingSpec& p) {
    if (!whole(emgRate) || !whole(p.rate))
        throw InputError(p.where, ProcessingSpec::kTypeName, p.name,
                         "resampling EMG from " + num(emgRate) + " Hz to rate=" + num(p.rate) +
                             " Hz needs whole-number rates");
    auto y =
        zeroPhase(butterHz(p.emg_highpass_order, {p.emg_highpass}, emgRate, FilterType::HighPass),
                  x, p, "the EMG");
    y = zeroPhase(butterHz(p.emg_lowpass_order, {p.emg_lowpass}, emgRate, FilterType::LowPass), y,
                  p, "the EMG");
    y = resamplePoly(y, int(std::lround(p.rate)), int(std::lround(emgRate)));
    return movingRms(rectify(y), p.rms_window);
}

std::vector<std::size_t> fullExtensions(const std::vector<double>& position, double rate,
                                        const std::string& extensionAt, const ProcessingSpec& p) {
    std::vector<double> x = position;
    if (extensionAt == "min")
        for (auto& v : x) v = -v;
    return findPeaks(x, p.peak_distance * rate, p.peak_prominence);
}

ProcessedSession processSession(const DeviceData& device, const EmgData& emg,
                                const SessionSettings& settings) {
    const ProcessingSpec& p = settings.processing;
    const SessionSpec& s = settings.session;
    ProcessedSession out;

    // the device signals on the device's own uniform grid
    const std::vector<double> grid = uniformGrid(device.time.front(), device.time.back(), p.rate);
    const std::vector<double> position = processPosition(device, grid, p);
    const std::array<double, 3> bias = forceBias(device, p);
    std::array<std::vector<double>, 3> force;
    for (int k = 0; k < 3; ++k) force[k] = processForce(device, k, bias[k], grid, p);

    // the EMG envelopes, then the span both recordings cover
    std::size_t first = 0, last = grid.size() - 1;
    std::vector<std::vector<double>> envelopes;
    if (!emg.empty()) {
        const double emgRate = s.emg_rate;
        std::vector<double> emgIndex(emg.time.size());
        std::iota(emgIndex.begin(), emgIndex.end(), 0.0);
        std::vector<double> envelopeTime;
        for (std::size_t c = 0; c < emg.channels.size(); ++c) {
            const auto env = emgEnvelope(emg.values[c], emgRate, p);
            if (envelopeTime.empty()) {
                std::vector<double> position(env.size());
                for (std::size_t k = 0; k < env.size(); ++k) position[k] = k * emgRate / p.rate;
                envelopeTime = interpolateLinear(emgIndex, emg.time, position);
            }
            envelopes.push_back(interpolateLinear(envelopeTime, env, grid));
        }
        const double t0 = std::max(grid.front(), envelopeTime.front()),
                     t1 = std::min(grid.back(), envelopeTime.back());
        while (first < grid.size() && grid[first] < t0 - 1e-9) ++first;
        while (last > first && grid[last] > t1 + 1e-9) --last;
        if (t1 <= t0 || last <= first)
            throw InputError(SourceLocation{emg.file, 0}, "", "",
                             "covers " + num(emg.time.front()) + " to " + num(emg.time.back()) +
                                 " s, which does not overlap the device file's " +
                                 num(device.time.front()) + " to " + num(device.time.back()) +
                                 " s");
    }
    auto span = [&](const std::vector<double>& x) {
        return std::vector<double>(x.begin() + first, x.begin() + last + 1);
    };
    out.time = span(grid);
    const std::vector<double> positionSpan = span(position);

    // cycles
    const std::vector<std::size_t> starts = fullExtensions(positionSpan, p.rate, s.extension_at, p);
    out.cycles = splitCycles(out.time, starts, p.max_duration_deviation);
    if (out.cycles.keptCount() == 0)
        throw InputError(SourceLocation{device.file, 0}, "", "",
                         "found " + std::to_string(starts.size()) +
                             " full extensions and no usable cycle (expected at least two "
                             "full extensions, at the motor position's " +
                             s.extension_at +
                             "; check Session extension_at and Processing peak_distance, "
                             "peak_prominence)");

    // the angle from full extension, positive towards flexion
    const double sign = s.extension_at == "min" ? 1.0 : -1.0;
    double extension = 0;
    for (std::size_t k = 0; k < out.cycles.durations.size(); ++k)
        if (out.cycles.kept[k]) extension += positionSpan[out.cycles.bounds[k]];
    extension /= out.cycles.keptCount();
    std::vector<double> angle(positionSpan.size());
    for (std::size_t i = 0; i < angle.size(); ++i)
        angle[i] = sign * (positionSpan[i] - extension) * kDeg;
    out.names = {"motor_angle", "motor_speed", "force_x", "force_y", "force_z"};
    out.values = {angle, gradient(angle, 1 / p.rate), span(force[0]), span(force[1]),
                  span(force[2])};
    out.emgChannels = emg.channels;
    for (std::size_t c = 0; c < emg.channels.size(); ++c) {
        out.names.push_back(emg.channels[c]);
        out.values.push_back(span(envelopes[c]));
    }

    // cut, normalise, average
    auto stats = [&](const std::vector<double>& x) {
        std::vector<std::vector<double>> cycles;
        for (std::size_t k = 0; k < out.cycles.durations.size(); ++k)
            if (out.cycles.kept[k])
                cycles.push_back(normaliseCycle(out.time, x, out.cycles.bounds[k],
                                                out.cycles.bounds[k + 1], p.cycle_points));
        return cycleStatistics(cycles);
    };
    for (const auto& x : out.values) out.statistics.push_back(stats(x));

    double emgScale = 1.0;
    if (!emg.empty() && !p.normalise_to.empty()) {
        const auto it = std::find(emg.channels.begin(), emg.channels.end(), p.normalise_to);
        if (it == emg.channels.end()) {
            std::string list;
            for (const auto& c : emg.channels) list += (list.empty() ? "" : ", ") + c;
            throw InputError(p.where, ProcessingSpec::kTypeName, p.name,
                             "normalise_to '" + p.normalise_to +
                                 "' names no EMG channel (the channels are " + list + ")");
        }
        const auto& ref = out.statistics[5 + (it - emg.channels.begin())].mean;
        emgScale = *std::max_element(ref.begin(), ref.end());
        if (!(emgScale > 0)) emgScale = 1.0;
        for (std::size_t c = 0; c < emg.channels.size(); ++c) {
            for (auto& v : out.values[5 + c]) v /= emgScale;
            for (auto& v : out.statistics[5 + c].mean) v /= emgScale;
            for (auto& v : out.statistics[5 + c].std) v /= emgScale;
        }
    }

    // tables
    std::vector<std::string> columns{"phase"};
    for (const auto& n : out.names) {
        columns.push_back(n + "_mean");
        columns.push_back(n + "_std");
    }
    out.cycleTable = Table(columns);
    out.cycleTable.name = "handexo cycles";
    out.cycleTable.inDegrees = true;
    for (int i = 0; i < p.cycle_points; ++i) {
        std::vector<double> row{100.0 * i / (p.cycle_points - 1)};
        for (const auto& st : out.statistics) {
            row.push_back(st.mean[i]);
            row.push_back(st.std[i]);
        }
        out.cycleTable.appendRow(row);
    }
    std::vector<std::string> signalColumns{"time"};
    signalColumns.insert(signalColumns.end(), out.names.begin(), out.names.end());
    out.signalTable = Table(signalColumns);
    out.signalTable.inDegrees = true;
    out.signalTable.reserve(out.time.size());
    for (std::size_t i = 0; i < out.time.size(); ++i) {
        std::vector<double> row{out.time[i]};
        for (const auto& x : out.values) row.push_back(x[i]);
        out.signalTable.appendRow(row);
    }

    // summary
    const auto& meanAngle = out.statistics[0].mean;
    const std::size_t peak =
        std::max_element(meanAngle.begin(), meanAngle.end()) - meanAngle.begin();
    const int axis = p.force_axis[0] - 'x';
    const auto& meanForce = out.statistics[2 + axis].mean;
    auto extreme = [&](std::size_t lo, std::size_t hi) {
        double best = meanForce[lo];
        for (std::size_t i = lo; i <= hi; ++i)
            if (std::abs(meanForce[i]) > std::abs(best)) best = meanForce[i];
        return best;
    };
    std::vector<double> rom;
    for (std::size_t k = 0; k < out.cycles.durations.size(); ++k) {
        if (!out.cycles.kept[k]) continue;
        const auto b = angle.begin() + out.cycles.bounds[k],
                   e = angle.begin() + out.cycles.bounds[k + 1] + 1;
        rom.push_back(*std::max_element(b, e) - *std::min_element(b, e));
    }
    const double romMean = std::accumulate(rom.begin(), rom.end(), 0.0) / rom.size();
    double romVar = 0;
    for (double r : rom) romVar += (r - romMean) * (r - romMean);
    nlohmann::json& j = out.summary;
    j["device_file"] = device.file;
    j["emg_file"] = emg.file;
    j["cycles"] = {{"detected", out.cycles.durations.size()},
                   {"kept", out.cycles.keptCount()},
                   {"rejected", out.cycles.rejectedCount()}};
    j["mean_cycle_duration_s"] = out.cycles.meanKeptDuration();
    j["range_of_motion_deg"] = *std::max_element(meanAngle.begin(), meanAngle.end()) -
                               *std::min_element(meanAngle.begin(), meanAngle.end());
    j["range_of_motion_per_cycle_deg"] = {
        {"mean", romMean}, {"std", rom.size() > 1 ? std::sqrt(romVar / (rom.size() - 1)) : 0.0}};
    j["peak_flexion_phase_percent"] = 100.0 * peak / (p.cycle_points - 1);
    j["force_axis"] = p.force_axis;
    j["peak_flexion_force_N"] = extreme(0, peak);
    j["peak_extension_force_N"] = extreme(peak, meanForce.size() - 1);
    j["force_bias_N"] = bias;
    j["full_extension_position_rad"] = extension;
    j["extension_at"] = s.extension_at;
    j["rate_hz"] = p.rate;
    j["analysed_span_s"] = {out.time.front(), out.time.back()};
    j["emg_channels"] = emg.channels;
    if (!emg.empty() && !p.normalise_to.empty()) {
        j["emg_normalised_to"] = p.normalise_to;
        j["emg_normalisation"] = emgScale;
    }
    j["signals"] = out.names;
    // the settings it was processed with, so that a simulation can be processed alike
    nlohmann::json processing = nlohmann::json::object();
    for (const auto& a : sessionRegistry().get(ProcessingSpec::kTypeName).attributes->attributes())
        processing[a.name()] = a.format(p);
    j["processing"] = processing;
    return out;
}

}  // namespace handexo::signal
