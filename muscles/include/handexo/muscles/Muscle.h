#pragma once
/// \file
/// What load sharing and a study need of a muscle: a musculotendon unit on a via-point path that
/// pulls its path with a State-held tension. HillMuscle (Thelen 2003) and DeGrooteMuscle (De
/// Groote et al. 2016) implement it; a muscle model of one's own derives from MuscleOf<Spec>.
///
/// \par What an implementation provides
/// The force model only, as functions of the path length L_MT (m) and lengthening speed v_MT
/// (m/s, lengthening positive):
///  - calcMaxActiveForce: the maximum attainable active force along the tendon at this state, N,
///    >= 0 (eq. 3's f_max; what static optimization scales by the activation);
///  - calcPassiveForce: the passive force along the tendon at this state, N (activation 0);
///  - calcTension: the musculotendon tension at activation a in [0, 1], N.
/// The path (validation, body look-up, the Force::Custom that applies the tension, moment arms)
/// is Muscle's own and the same for every model.
///
/// \par Outputs
/// addOutputs() declares, for every muscle type: length, lengthening_speed,
/// moment_arm_<coordinate> (one per spanned coordinate), max_active_force, passive_force,
/// tension. A type adds its own after them.
///
/// \par A muscle of one's own
/// \code
/// struct LinearMuscleSpec : SpecOf<LinearMuscleSpec> {
///     static constexpr const char* kTypeName = "LinearMuscle";
///     double max_isometric_force = 0;
///     std::vector<PathPointSpec> path_points;
/// };
/// class LinearMuscle : public MuscleOf<LinearMuscleSpec> {
///     using MuscleOf::MuscleOf;
///     double calcMaxActiveForce(double, double) const override { return
///     spec().max_isometric_force; } double calcPassiveForce(double, double) const override {
///     return 0; } double calcTension(double L, double v, double a) const override { return a *
///     ...; }
/// };
/// \endcode
/// and register it with Registry::add<LinearMuscleSpec, LinearMuscle>(doc, attributes, outputs),
/// its attribute table holding addPathPoints<LinearMuscleSpec>() (examples/LinearMuscle.cpp).
/// Its path then takes every kind of point (PathPointSpec.h); it takes `<PathWrap>` children too
/// when its spec has `std::vector<PathWrapSpec> path_wraps` (PathWrapSpec.h), as HillMuscle's and
/// DeGrooteMuscle's do.

#include <cmath>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "handexo/base/Component.h"
#include "handexo/base/Output.h"
#include "handexo/base/PhysicalLimits.h"
#include "handexo/muscles/AppliedTension.h"
#include "handexo/muscles/MusclePath.h"
#include "handexo/muscles/PathPointSpec.h"
#include "handexo/muscles/PathWrapSpec.h"

namespace handexo {

class WrapObject;

class Muscle : public Component {
public:
    ComponentKind kind() const final { return ComponentKind::Muscle; }

    /// The path's points of every kind in file order, origin first, insertion last.
    virtual const std::vector<PathPointSpec>& pathPoints() const = 0;
    /// The path's wraps in file order (none unless the spec has `path_wraps`).
    virtual const std::vector<PathWrapSpec>& pathWraps() const;
    /// The muscle's force scale F0, N (the viewer's colour scale, summaries).
    virtual double getMaxIsometricForce() const = 0;

    /// Maximum attainable active force along the tendon at this state, N, >= 0.
    virtual double calcMaxActiveForce(double pathLength, double lengtheningSpeed) const = 0;
    /// Passive force along the tendon at this state (activation 0), N.
    virtual double calcPassiveForce(double pathLength, double lengtheningSpeed) const = 0;
    /// Musculotendon tension at `activation` in [0, 1], N.
    virtual double calcTension(double pathLength, double lengtheningSpeed,
                               double activation) const = 0;

    // the path, the same for every muscle model (a type that overrides these calls them)
    /// At least two points always in the path; no segment of zero length between fixed points;
    /// conditional ranges, moving points' functions, wrap methods and ranges (each at its line).
    void validate(Diagnostics& diagnostics) const override;
    /// Every point's body names a Body, every coordinate a point reads exists, every PathWrap
    /// names a wrap object (each reported at its element's line, with a did-you-mean).
    void connect(ConnectContext& context) override;
    /// The points' bodies and (once connected) the wrap objects' bodies.
    std::vector<std::string> requiredBodies() const override;
    /// The joints that create the coordinates the points read (once connected).
    std::vector<std::string> requiredComponents() const override { return m_pathJoints; }
    /// One Force::Custom pulling the path with the State-held tension (0 N by default).
    void addToSystem(SystemBuilder& builder) const override;

    /// The path bound to `model` (resolve once, evaluate every frame).
    MusclePath bindPath(const Model& model) const;
    /// The handle on this muscle's applied tension in `model` (resolve once, set every frame).
    AppliedTension bindTension(const Model& model) const;

    /// The muscle in a built model: its path and its applied tension, resolved once.
    class Handle {
    public:
        const Muscle& muscle() const { return *m_muscle; }
        const MusclePath& path() const { return m_path; }
        const AppliedTension& tension() const { return m_tension; }
        /// The path at `state` (Velocity), lengthening speed included.
        PathGeometry calcGeometry(const SimTK::State& state) const;

    private:
        friend class Muscle;
        Handle(const Muscle& muscle, MusclePath path, AppliedTension tension)
            : m_muscle(&muscle), m_path(std::move(path)), m_tension(tension) {}
        const Muscle* m_muscle;
        MusclePath m_path;
        AppliedTension m_tension;
    };
    Handle bind(const Model& model) const;

    /// Declares the outputs every muscle has (see the file comment) in `table`.
    static void addOutputs(OutputTable& table);
    /// The attribute table of a <PathPoint>, <ConditionalPathPoint> or <MovingPathPoint> child.
    static std::shared_ptr<const AttributeTable> pathPointAttributes(
        PathPointKind kind = PathPointKind::Fixed);
    /// The attribute table of a <PathWrap> child.
    static std::shared_ptr<const AttributeTable> pathWrapAttributes();

private:
    std::vector<const WrapObject*> m_wrapObjects;  // connect(): the object each PathWrap names
    std::vector<std::string> m_pathJoints;         // connect(): joints of the points' coordinates
};

namespace detail {
/// Whether spec S has `std::vector<PathWrapSpec> path_wraps`.
template <class S, class = void>
struct HasPathWraps : std::false_type {};
template <class S>
struct HasPathWraps<S, std::void_t<decltype(&S::path_wraps)>> : std::true_type {};
}  // namespace detail

/// Base of a muscle type whose spec `Spec` has `std::vector<PathPointSpec> path_points` and
/// `double max_isometric_force` (N).
template <class Spec>
class MuscleOf : public ComponentOf<Spec, Muscle> {
public:
    using ComponentOf<Spec, Muscle>::ComponentOf;
    const std::vector<PathPointSpec>& pathPoints() const override {
        return this->spec().path_points;
    }
    const std::vector<PathWrapSpec>& pathWraps() const override {
        if constexpr (detail::HasPathWraps<Spec>::value)
            return this->spec().path_wraps;
        else
            return Muscle::pathWraps();
    }
    double getMaxIsometricForce() const override { return this->spec().max_isometric_force; }
};

/// Adds the children of a muscle spec S's path to `table`: `<PathPoint>`,
/// `<ConditionalPathPoint>` and `<MovingPathPoint>` into its `path_points` in file order, and
/// `<PathWrap>` into its `path_wraps` when S has one.
template <class S>
void addPathPoints(AttributeTable& table) {
    using K = PathPointKind;
    const auto add = [&](K kind, const char* doc) {
        table.children<S, PathPointSpec, K>(pathPointTag(kind), &S::path_points,
                                            &PathPointSpec::kind, kind,
                                            Muscle::pathPointAttributes(kind), doc);
    };
    add(K::Fixed,
        "a point fixed on a body; the points in file order, origin first, insertion last");
    add(K::Conditional,
        "a point fixed on a body, in the path while a coordinate lies in a range (a via point)");
    add(K::Moving,
        "a point whose location on its body is x(q1), y(q2), z(q3): three <Function> children");
    if constexpr (detail::HasPathWraps<S>::value)
        table.children<S, PathWrapSpec>("PathWrap", &S::path_wraps, Muscle::pathWrapAttributes(),
                                        "a wrap object the path wraps over; applied in file order");
}

}  // namespace handexo
