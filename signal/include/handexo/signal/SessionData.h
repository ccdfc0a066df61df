#pragma once
/// \file
/// A session's recordings, read and checked: the device file (time in s, motor position converted
/// to rad, force x, y, z in N, about 155 Hz with uneven steps) and the optional EMG file (time in
/// s, one column per channel, about 2000 Hz). Every problem names the file, the line (or .mat
/// element) or column, and what was expected.

#include <array>
#include <string>
#include <vector>

#include "handexo/signal/Recording.h"
#include "handexo/signal/SessionSettings.h"

namespace handexo::signal {

struct DeviceData {
    std::string file;
    std::vector<double> time;                  ///< s, strictly increasing
    std::vector<double> position;              ///< motor position, rad
    std::array<std::vector<double>, 3> force;  ///< N, as recorded (bias not removed)
};

struct EmgData {
    std::string file;
    std::vector<double> time;  ///< s, strictly increasing
    std::vector<std::string> channels;
    std::vector<std::vector<double>> values;  ///< one per channel, in the file's unit
    bool empty() const { return channels.empty(); }
};

/// Reads the session's device file (Session device, resolved against the session's folder).
DeviceData readDeviceData(const SessionSettings& settings);
/// Reads the session's EMG file; an empty EmgData when the session has none.
EmgData readEmgData(const SessionSettings& settings);

/// Largest EMG value accepted, in the file's unit (V, mV or uV: 1e6 uV is 1 V, beyond any
/// surface EMG): larger values overflow the envelope's squares.
constexpr double kMaxEmg = 1e6;

/// InputError at the first value of `x` beyond `limit` in magnitude (column `column` of `r`,
/// `unit` for the message).
void checkMagnitude(const Recording& r, const std::vector<double>& x, const std::string& column,
                    double limit, const std::string& unit);
/// InputError at the first non-finite value of `x` (column `column` of `r`).
void checkFinite(const Recording& r, const std::vector<double>& x, const std::string& column);
/// InputError unless t strictly increases, has at least `minSamples` samples, and its mean rate
/// is within `tolerance` (relative) of `nominalRate` Hz (the two attributes name the settings).
void checkTime(const Recording& r, const std::vector<double>& t, const std::string& column,
               double nominalRate, double tolerance, const std::string& rateAttribute,
               const std::string& toleranceAttribute, std::size_t minSamples = 16);

/// "NAME" or "NAME=COLUMN" entries of Session emg_channels as (channel, column) pairs.
std::vector<std::pair<std::string, std::string>> emgChannelColumns(const std::string& list);

}  // namespace handexo::signal
