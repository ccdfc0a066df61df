#pragma once
/// \file
/// The `<Study>` element of a study file: how long to simulate, how often to report and which
/// integrator to use. A study file is a model file (it includes the model) with a Study, the
/// PrescribedCoordinates, one controller and a LoadSharing element.

#include "handexo/core/Component.h"

namespace handexo {

struct StudySettingsSpec : SpecOf<StudySettingsSpec> {
    static constexpr const char* kTypeName = "Study";
    double duration = 1.5;           ///< s
    double report_interval = 0.001;  ///< s, one table row (and one load-sharing solve) each
    /// rk_merson | rk3 | rk_feldberg | semi_explicit_euler2 | cpodes
    std::string integrator = "rk_merson";
    double accuracy = 1e-4;  ///< relative error per step, for error-controlled integrators
    double fixed_step = 0;   ///< s; > 0 runs the integrator at this fixed step instead
    double oscillation_window = 0.15;    ///< s, smoothing window of the oscillation index
    double oscillation_threshold = 0.1;  ///< oscillation_index above which a run is "oscillating"
};

class StudySettings : public ComponentOf<StudySettingsSpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Setting; }
    void validate(Diagnostics& diagnostics) const override;
    void addToSystem(SystemBuilder&) const override {}
    static std::shared_ptr<const AttributeTable> attributes();
};

/// The `<LoadSharing>` element: paper eq. 3 and how it is solved at every reported frame.
struct LoadSharingSettingsSpec : SpecOf<LoadSharingSettingsSpec> {
    static constexpr const char* kTypeName = "LoadSharing";
    std::string solver = "auto";   ///< auto (direct when p = 2) | direct | ipopt
    double p = 2;                  ///< activation exponent
    double w = 100;                ///< residual weight
    double a_min = 0;              ///< lower activation bound
    bool include_passive = false;  ///< passive fibre forces in the moments (OpenSim SO: no)
    double tolerance = 1e-10;      ///< Ipopt tol
    int max_iterations = 200;      ///< per frame
    /// the index joints the muscles must balance (space-separated coordinate names)
    std::string coordinates = "mcp_flexion mcp_abduction pip_flexion dip_flexion";

    std::vector<std::string> coordinateList() const;
};

class LoadSharingSettings : public ComponentOf<LoadSharingSettingsSpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Setting; }
    void validate(Diagnostics& diagnostics) const override;
    void addToSystem(SystemBuilder&) const override {}
    static std::shared_ptr<const AttributeTable> attributes();
};

}  // namespace handexo
