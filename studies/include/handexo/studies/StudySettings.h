#pragma once
/// \file
/// The `<Study>` element of a study file: how long to simulate, how often to report and which
/// integrator to use. A study file is a model file (it includes the model) with a Study, the
/// PrescribedCoordinates, one controller and a LoadSharing element.

#include "handexo/base/Component.h"

namespace handexo {

struct StudySettingsSpec : SpecOf<StudySettingsSpec> {
    static constexpr const char* kTypeName = "Study";
    double duration = 1.5;           ///< s
    double report_interval = 0.001;  ///< s, the frame interval: one load-sharing solve each
    /// The coordinate whose motion defines the run's phases (closing while its speed >= 0,
    /// opening otherwise); its value and speed lead the default columns, and a muscle with a
    /// positive moment arm about it at the start is a flexor. "": the first PrescribedCoordinate.
    std::string motion_coordinate;
    /// cpodes | rk_merson | rk3 | rk_feldberg | semi_explicit_euler2. The default, CPodes (BDF,
    /// Newton), is implicit: the ring spring-dampers on the light gears and thumb make the system
    /// stiff, which holds explicit methods to steps of ~0.3 ms (models/README.md).
    std::string integrator = "cpodes";
    double accuracy = 1e-3;  ///< relative error per step, for error-controlled integrators
    double fixed_step = 0;   ///< s; > 0 runs the integrator at this fixed step instead
    double oscillation_window = 0.15;    ///< s, smoothing window of the oscillation index
    double oscillation_threshold = 0.1;  ///< oscillation_index above which a run is "oscillating"
};

class StudySettings : public SettingOf<StudySettingsSpec> {
public:
    using SettingOf::SettingOf;
    void validate(Diagnostics& diagnostics) const override;
    static std::shared_ptr<const AttributeTable> attributes();
};

}  // namespace handexo
