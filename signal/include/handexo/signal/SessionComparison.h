#pragma once
/// \file
/// Simulation against measurement (paper section 3.2, Fig. 7 against Fig. 4): the simulated motor
/// angle and ring force, cut into the simulation's own cycles and time-normalised like the
/// measurement, laid over the measured cycle means; per signal the RMS difference, the peak and
/// trough differences, and the share of the cycle where the simulation lies within +-1 SD.
///
/// The simulated angle is taken from its first sample (full extension) in degrees, its sign chosen
/// so that flexion is positive, as the processed measurement's motor_angle. Forces are compared
/// axis by axis (simulated ring_force_* in the load cell's frame against the measured force_*).

#include <nlohmann/json.hpp>
#include <string>

#include "handexo/base/Table.h"
#include "handexo/signal/Figures.h"

namespace handexo::signal {

struct SessionComparison {
    Table table;  ///< phase, then sim_NAME, NAME_mean, NAME_std per compared signal
    nlohmann::json summary;
    Figure figure;
};

/// `simulation`: a study's timeseries (time, motor_angle, ring_force_x/y/z); `cycles`: a processed
/// session's cycles.csv. Throws InputError naming the file and column when one is missing.
SessionComparison compareSession(const Table& simulation, const std::string& simulationFile,
                                 const Table& cycles, const std::string& cyclesFile);

}  // namespace handexo::signal
