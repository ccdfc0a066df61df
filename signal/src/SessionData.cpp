#include "handexo/signal/SessionData.h"

#include <cmath>
#include <sstream>

#include "Format.h"
#include "handexo/base/PhysicalLimits.h"

namespace handexo::signal {

using detail::num;

void checkFinite(const Recording& r, const std::vector<double>& x, const std::string& column) {
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!std::isfinite(x[i]))
            throw InputError(r.where(i), "", "",
                             "column '" + column + "' " + (r.mat ? r.rowName(i) + " " : "") +
                                 "is " + num(x[i]) + "; expected a finite number");
}

void checkMagnitude(const Recording& r, const std::vector<double>& x, const std::string& column,
                    double limit, const std::string& unit) {
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!(std::abs(x[i]) <= limit))
            throw InputError(r.where(i), "", "",
                             "column '" + column + "' " + (r.mat ? r.rowName(i) + " " : "") +
                                 "is " + num(x[i]) + " " + unit + "; expected at most " +
                                 num(limit) + " " + unit + " in magnitude");
}

namespace {
// the recording a Session attribute names: a file that cannot be read at all is reported at the
// session file's line too
Recording readNamed(const SessionSettings& settings, const std::string& attribute,
                    const std::string& file) {
    const SessionSpec& s = settings.session;
    try {
        return readRecording(settings.resolve(file));
    } catch (const InputError& e) {
        const auto& ds = e.diagnostics();
        const bool wholeFile = ds.size() == 1 && ds.front().where.line == 0;
        if (!wholeFile || s.where.file.empty()) throw;
        const std::string& message = ds.front().message;
        const std::string& path = ds.front().where.file;
        // "recording file 'P' cannot be opened" names the file already; other messages do not
        const bool named = message.find("'" + path + "'") != std::string::npos;
        throw InputError(s.where, SessionSpec::kTypeName, s.name,
                         attribute + ": " + (named || path.empty() ? "" : path + ": ") + message);
    }
}
}  // namespace

void checkTime(const Recording& r, const std::vector<double>& t, const std::string& column,
               double nominalRate, double tolerance, const std::string& rateAttribute,
               const std::string& toleranceAttribute, std::size_t minSamples) {
    checkFinite(r, t, column);
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1]))
            throw InputError(r.where(i), "", "",
                             "column '" + column + "' " + (r.mat ? r.rowName(i) + " " : "") +
                                 "goes from " + num(t[i - 1]) + " to " + num(t[i]) +
                                 " s; expected strictly increasing time");
    if (t.size() < minSamples)
        throw InputError(SourceLocation{r.file, 0}, "", "",
                         "has " + std::to_string(t.size()) + " samples; expected at least " +
                             std::to_string(minSamples));
    const double rate = (t.size() - 1) / (t.back() - t.front());
    if (std::abs(rate - nominalRate) > tolerance * nominalRate)
        throw InputError(SourceLocation{r.file, 0}, "", "",
                         "samples at " + num(rate) + " Hz on average; expected " +
                             num(nominalRate) + " Hz within " + num(100 * tolerance) +
                             " % (Session " + rateAttribute + ", " + toleranceAttribute + ")");
}

std::vector<std::pair<std::string, std::string>> emgChannelColumns(const std::string& list) {
    std::vector<std::pair<std::string, std::string>> out;
    std::istringstream in(list);
    std::string item;
    while (in >> item) {
        const auto eq = item.find('=');
        if (eq == std::string::npos)
            out.emplace_back(item, item);
        else
            out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
    return out;
}

DeviceData readDeviceData(const SessionSettings& settings) {
    const SessionSpec& s = settings.session;
    if (s.device.empty())
        throw InputError(s.where, SessionSpec::kTypeName, s.name,
                         "no device file (set device, or give --device)");
    const Recording r = readNamed(settings, "device", s.device);
    DeviceData d;
    d.file = r.file;
    d.time = r.require(s.time_column, "the time (Session time_column)");
    d.position = r.require(s.position_column, "the motor position (Session position_column)");
    const std::string* forceColumns[3] = {&s.force_x_column, &s.force_y_column, &s.force_z_column};
    const char* axes = "xyz";
    for (int k = 0; k < 3; ++k)
        d.force[k] = r.require(*forceColumns[k], std::string("force ") + axes[k] +
                                                     " (Session force_" + axes[k] + "_column)");
    checkTime(r, d.time, s.time_column, s.device_rate, s.rate_tolerance, "device_rate",
              "rate_tolerance");
    checkFinite(r, d.position, s.position_column);
    for (int k = 0; k < 3; ++k) checkFinite(r, d.force[k], *forceColumns[k]);
    double toRad = 1.0;
    if (s.position_unit == "deg") toRad = M_PI / 180;
    if (s.position_unit == "ticks") toRad = 2 * M_PI / s.ticks_per_revolution;
    // values no device records: the filters and squares downstream would overflow on them
    checkMagnitude(r, d.position, s.position_column, limits::kAngle / toRad, s.position_unit);
    for (int k = 0; k < 3; ++k)
        checkMagnitude(r, d.force[k], *forceColumns[k], limits::kForce, "N");
    for (auto& p : d.position) p *= toRad;
    return d;
}

EmgData readEmgData(const SessionSettings& settings) {
    const SessionSpec& s = settings.session;
    EmgData e;
    if (s.emg.empty()) return e;
    const Recording r = readNamed(settings, "emg", s.emg);
    e.file = r.file;
    e.time = r.require(s.emg_time_column, "the EMG time (Session emg_time_column)");
    auto pairs = emgChannelColumns(s.emg_channels);
    if (pairs.empty())
        for (const auto& c : r.table.columns())
            if (c != s.emg_time_column) pairs.emplace_back(c, c);
    if (pairs.empty())
        throw InputError(SourceLocation{r.file, r.mat ? 0 : r.headerLine}, "", "",
                         "no EMG channel columns besides '" + s.emg_time_column + "'");
    for (const auto& [channel, column] : pairs) {
        e.channels.push_back(channel);
        e.values.push_back(r.require(column, "EMG channel " + channel + " (Session emg_channels)"));
    }
    checkTime(r, e.time, s.emg_time_column, s.emg_rate, s.emg_rate_tolerance, "emg_rate",
              "emg_rate_tolerance");
    for (std::size_t c = 0; c < pairs.size(); ++c) {
        checkFinite(r, e.values[c], pairs[c].second);
        checkMagnitude(r, e.values[c], pairs[c].second, kMaxEmg, "(EMG units)");
    }
    return e;
}

}  // namespace handexo::signal
