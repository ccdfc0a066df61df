#pragma once
/// \file
/// The `<LoadSharing>` element of a study file (StudySettings.h describes a study file).

#include <string>
#include <vector>

#include "handexo/base/Component.h"

namespace handexo {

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

class LoadSharingSettings : public SettingOf<LoadSharingSettingsSpec> {
public:
    using SettingOf::SettingOf;
    void validate(Diagnostics& diagnostics) const override;
    static std::shared_ptr<const AttributeTable> attributes();
};

}  // namespace handexo
