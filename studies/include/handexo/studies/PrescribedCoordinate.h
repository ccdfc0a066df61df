#pragma once
/// \file
/// Makes a coordinate an inverse-dynamics joint of a hybrid study: its motion follows a
/// trajectory through a Simbody `Motion` at position level (method Prescribed), and the torque it
/// needs is read with `findMotionForces` (HybridStudy).
///
/// \par XML
/// `<PrescribedCoordinate name="mcp" coordinate="mcp_flexion" shape="raised_cosine"
/// amplitude_deg="25" period="1.5" cycles="1"/>`; `shape="constant"` holds `offset`;
/// `shape="file"` follows column `column` of a CSV or .sto table (`file`, relative to the study
/// file; time in s; angles in rad unless the .sto says inDegrees=yes or `in_degrees="true"`)
/// through a natural cubic spline.
///
/// \par Checked at build
/// The trajectory must stay within the coordinate's declared range (its joint's range_min and
/// range_max) and below limits::kSpeed: a prescribed motion beyond either is an error at this
/// element's line, not a run.

#include <memory>

#include "handexo/base/Component.h"
#include "handexo/studies/Trajectory.h"

namespace handexo {

struct CoordinateInfo;

struct PrescribedCoordinateSpec : SpecOf<PrescribedCoordinateSpec> {
    static constexpr const char* kTypeName = "PrescribedCoordinate";
    std::string coordinate;          ///< the coordinate to drive (a pin's)
    std::string shape = "constant";  ///< constant | raised_cosine | file
    double offset = 0;               ///< rad: the constant value, or the cosine's base
    double amplitude = 0;            ///< rad, raised cosine rise
    double period = 1.5;             ///< s, raised cosine period
    int cycles = 1;                  ///< raised cosine repetitions (0: for ever)
    double start_time = 0;           ///< s, raised cosine start
    std::string file;                ///< table for shape="file"
    std::string column;              ///< its column (default: the coordinate's name)
    bool in_degrees = false;         ///< the table's angles are in degrees
};

class PrescribedCoordinate : public ComponentOf<PrescribedCoordinateSpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Constraint; }
    void validate(Diagnostics& diagnostics) const override;
    void connect(ConnectContext& context) override;
    std::vector<std::string> requiredComponents() const override { return {m_joint}; }
    void addToSystem(SystemBuilder& builder) const override;
    void summarize(const Model& model, const SimTK::State& state,
                   nlohmann::json& summary) const override;

    const Trajectory& trajectory() const { return *m_trajectory; }
    static std::shared_ptr<const AttributeTable> attributes();

private:
    /// Throws InputError when the trajectory leaves c's range or exceeds limits::kSpeed.
    void checkTrajectory(const CoordinateInfo& c) const;

    std::string m_joint;
    std::shared_ptr<const Trajectory> m_trajectory;  // made in connect (reads the file once)
    double m_begin = 0, m_end = 0;                   // s: where the trajectory changes
};

}  // namespace handexo
