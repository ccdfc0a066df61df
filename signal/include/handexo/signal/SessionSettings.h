#pragma once
/// \file
/// The session file: which recorded files make a session, how their columns are named, and the
/// processing parameters of the paper's section 3.1 (each declared once, with the paper's value as
/// its default, unit and bounds). It is a model-format file:
///
/// \code{.xml}
/// <handexo version="1">
///   <Session name="session" device="device.csv" emg="emg.csv" position_unit="ticks"/>
///   <Processing name="processing" position_cutoff="8" peak_prominence_deg="5"/>
/// </handexo>
/// \endcode
///
/// Both elements are optional (defaults apply); file names are relative to the session file.

#include <string>

#include "handexo/base/ComponentSpec.h"
#include "handexo/base/ModelSpec.h"
#include "handexo/base/Registry.h"

namespace handexo::signal {

/// Where a session's recordings are and how to read them.
struct SessionSpec : SpecOf<SessionSpec> {
    static constexpr const char* kTypeName = "Session";
    std::string device;                ///< device file (.csv, .sto or .mat)
    std::string emg;                   ///< EMG file; empty: no EMG
    std::string time_column = "time";  ///< s
    std::string position_column = "motor_position";
    std::string position_unit = "rad";  ///< rad | deg | ticks
    int ticks_per_revolution = 4096;    ///< encoder ticks per motor revolution (Dynamixel: 4096)
    std::string force_x_column = "force_x";  ///< N
    std::string force_y_column = "force_y";  ///< N
    std::string force_z_column = "force_z";  ///< N
    std::string emg_time_column = "time";    ///< s
    /// EMG channels, space-separated, each NAME (the column) or NAME=COLUMN; empty: every column
    /// of the EMG file but its time
    std::string emg_channels;
    double device_rate = 155;          ///< Hz, nominal rate of the device loop
    double emg_rate = 2000;            ///< Hz
    double rate_tolerance = 0.2;       ///< accepted relative deviation of a file's mean rate
    double emg_rate_tolerance = 0.01;  ///< the same for the EMG file (a hardware clock)
    std::string extension_at = "min";  ///< min | max: full extension is this motor position extreme
};

/// The pipeline's parameters (paper section 3.1).
struct ProcessingSpec : SpecOf<ProcessingSpec> {
    static constexpr const char* kTypeName = "Processing";
    double rate = 350;  ///< Hz, the common uniform rate
    int position_order = 4;
    double position_cutoff = 8;  ///< Hz, low-pass of the motor position
    int force_order = 4;
    double force_cutoff = 10;                   ///< Hz, low-pass of the force
    std::string bias = "mean";                  ///< mean (of the first bias_samples) | given | none
    int bias_samples = 1000;                    ///< device samples averaged for the force bias
    double bias_x = 0, bias_y = 0, bias_z = 0;  ///< N, when bias = given
    int emg_highpass_order = 4;
    double emg_highpass = 20;  ///< Hz
    int emg_lowpass_order = 4;
    double emg_lowpass = 500;          ///< Hz
    int rms_window = 30;               ///< samples at `rate` (overlap rms_window - 1)
    std::string normalise_to = "FDI";  ///< EMG channel whose cycle-mean maximum is 1; "" none
    double peak_distance = 0.75;       ///< s, shortest time between two full extensions
    double peak_prominence = 5 * 3.14159265358979323846 / 180;  ///< rad (5 deg) of motor position
    double max_duration_deviation = 0.3;  ///< reject cycles this far (relative) from the median
    int cycle_points = 101;               ///< points per normalised cycle (phase 0..100 %)
    std::string padding = "matlab";       ///< filtfilt padding: matlab (3 order) | scipy
    std::string force_axis = "z";         ///< x | y | z: the force of the summary's peaks
};

/// Registers Session and Processing (their attribute tables) for reading and --set edits.
void registerSessionTypes(Registry& registry);
/// The registry holding just those two types.
const Registry& sessionRegistry();

/// A session: its settings and the folder its relative file names resolve against.
struct SessionSettings {
    SessionSpec session;
    ProcessingSpec processing;
    std::string baseDir;  ///< "" for the current directory
    /// `file` resolved against baseDir ("" stays "")
    std::string resolve(const std::string& file) const;
};

/// A ModelSpec holding a default Session and Processing (for edits when there is no file).
ModelSpec defaultSessionSpec();
/// Reads a session file (Session and Processing optional, nothing else allowed); a missing
/// element is added with its defaults (named "session" or "processing").
ModelSpec readSessionSpec(const std::string& path);
/// The same from text; `fileName` is used in messages and to resolve the recordings.
ModelSpec readSessionString(const std::string& xml, const std::string& fileName);
/// The element `key` names, for --set edits: "session" or "processing" (whatever the element's
/// own name), or the element's name. nullptr when none.
ComponentSpec* findSessionElement(ModelSpec& spec, const std::string& key);
/// Extracts the settings (adding defaults for a missing element). Throws InputError for an
/// unknown element or invalid combination (e.g. a cutoff above Nyquist).
SessionSettings sessionSettings(const ModelSpec& spec);

}  // namespace handexo::signal
