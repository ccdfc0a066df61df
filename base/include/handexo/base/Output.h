#pragma once
/// \file
/// Outputs: the quantities a component type offers at a State, each declared once with its name,
/// unit, the Simbody stage it needs, a one-line doc and how to compute it (as OpenSim's
/// `OpenSim_DECLARE_OUTPUT` and Drake's output ports do). A report records them, an analysis or a
/// control law reads them, `handexo schema TYPE` and `handexo validate --json` list them.
///
/// \par Declaring
/// A type's table is built once, in a static `outputs()` beside its `attributes()`:
/// \code
///   auto t = std::make_shared<OutputTable>();
///   t->add<RingBushing>("power", "W", OutputStage::Velocity, "power the spring-dampers dissipate",
///       [](const RingBushing::Handle& h, const SimTK::State& s) { return h.calcOutputs(s).power;
///       });
/// \endcode
/// The function gets the component's handle (`C::bind(model)`, resolved once per binding) and a
/// State realized to the declared stage, and returns a double (Real), a Vec3 or a Quaternion;
/// the value type is taken from its return type.
///
/// \par Addressing
/// An output is found by its path `OWNER.NAME`: OWNER is the component's name, except for a
/// joint's per-coordinate outputs, whose owner is the coordinate (`mcp_flexion.value`). A Vec3
/// output records as three columns NAME_x, NAME_y, NAME_z; a quaternion as NAME_w, _x, _y, _z.
/// Families (one output per spanned coordinate, say) are declared with a `<placeholder>` in
/// their name and expanded when bound (`moment_arm_<coordinate>` -> `moment_arm_mcp_flexion`).
///
/// This header includes no Simbody: the functions it stores are defined where Simbody is.

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "handexo/base/Attribute.h"
#include "handexo/base/Component.h"

namespace SimTK {
class State;
}

namespace handexo {

class Component;
class Model;

/// The Simbody stage a State must be realized to before an output is evaluated.
enum class OutputStage { Time, Position, Velocity, Dynamics, Acceleration };
std::string toString(OutputStage stage);

/// What one value of an output is.
enum class OutputType { Real, Vec3, Quaternion };
std::string toString(OutputType type);
/// Numbers in one value: 1, 3 or 4.
int outputWidth(OutputType type);
/// Suffixes of an output's columns: {""}, {"_x", "_y", "_z"} or {"_w", "_x", "_y", "_z"}.
const std::vector<std::string>& outputSuffixes(OutputType type);

/// A rotation as a unit quaternion (w, x, y, z), w >= 0.
using Quaternion = std::array<double, 4>;

/// An output's declaration.
struct OutputInfo {
    std::string name;  ///< e.g. "force"; a family's has a placeholder: "moment_arm_<coordinate>"
    OutputType type = OutputType::Real;
    std::string unit;  ///< SI ("" for a dimensionless value)
    OutputStage stage = OutputStage::Position;
    std::string doc;             ///< one line: what it is, in which frame
    bool perCoordinate = false;  ///< owned by each coordinate the component provides
};

/// Writes the value at a State (realized to the output's stage) into `out` (width numbers).
using OutputFunction = std::function<void(const SimTK::State& state, double* out)>;

/// One output of one component of a built model, its names resolved to handles once.
struct BoundOutput {
    std::string owner;  ///< the component, or the coordinate for per-coordinate outputs
    std::string name;   ///< the output's name, a family's placeholder filled in
    const OutputInfo* info = nullptr;
    OutputFunction calc;
    std::string path() const { return owner + "." + name; }
    int width() const { return outputWidth(info->type); }
};

namespace detail {
inline void storeOutput(double* out, double v) {
    out[0] = v;
}
inline void storeOutput(double* out, const Vec3& v) {
    for (int i = 0; i < 3; ++i) out[i] = v[i];
}
inline void storeOutput(double* out, const Quaternion& v) {
    for (int i = 0; i < 4; ++i) out[i] = v[i];
}
template <class T>
constexpr OutputType outputTypeOf() {
    using V = std::decay_t<T>;
    static_assert(
        std::is_same_v<V, double> || std::is_same_v<V, Vec3> || std::is_same_v<V, Quaternion>,
        "an output returns a double, a Vec3 or a Quaternion");
    if constexpr (std::is_same_v<V, double>)
        return OutputType::Real;
    else if constexpr (std::is_same_v<V, Vec3>)
        return OutputType::Vec3;
    else
        return OutputType::Quaternion;
}
/// Replaces the `<...>` placeholder of a family's name by `value`.
std::string fillPlaceholder(const std::string& pattern, const std::string& value);
}  // namespace detail

/// The outputs one component type declares.
class OutputTable {
public:
    /// Binds an entry to component `c` of `model` (one BoundOutput, or several for a family).
    using Binder = std::function<std::vector<BoundOutput>(const Component& c, const Model& model,
                                                          const OutputInfo& info)>;
    struct Entry {
        OutputInfo info;
        Binder bind;
    };

    /// An output computed as f(handle, state) from the handle `C::bind(model)` returns.
    template <class C, class F>
    OutputInfo& add(std::string name, std::string unit, OutputStage stage, std::string doc, F f);
    /// A family: one output per name `names(c, model)` returns (filling the placeholder of
    /// `pattern`), computed as f(handle, index, state).
    template <class C, class Names, class F>
    OutputInfo& addFamily(std::string pattern, std::string unit, OutputStage stage, std::string doc,
                          Names names, F f);
    /// One output per coordinate the component provides (Component::providedCoordinates()),
    /// owned by that coordinate and computed as f(handle, coordinate, state), the handle being
    /// `C::bindCoordinate(model, coordinate)`.
    template <class C, class F>
    OutputInfo& addPerCoordinate(std::string name, std::string unit, OutputStage stage,
                                 std::string doc, F f);
    /// A declaration with its own binder (for what the helpers above cannot express).
    OutputInfo& add(OutputInfo info, Binder bind);

    const std::vector<Entry>& entries() const { return m_entries; }
    bool empty() const { return m_entries.empty(); }
    /// Every output of `c` in `model`, in declaration order.
    std::vector<BoundOutput> bind(const Component& c, const Model& model) const;

private:
    std::vector<Entry> m_entries;
};

// ---- template definitions ------------------------------------------------------------------

template <class C, class F>
OutputInfo& OutputTable::add(std::string name, std::string unit, OutputStage stage, std::string doc,
                             F f) {
    using Handle = decltype(std::declval<const C&>().bind(std::declval<const Model&>()));
    using Value = std::invoke_result_t<F, const Handle&, const SimTK::State&>;
    OutputInfo info{std::move(name), detail::outputTypeOf<Value>(), std::move(unit), stage,
                    std::move(doc)};
    return add(
        std::move(info), [f](const Component& c, const Model& model, const OutputInfo& declared) {
            const Handle h = static_cast<const C&>(c).bind(model);
            OutputFunction calc = [h, f](const SimTK::State& s, double* out) {
                detail::storeOutput(out, f(h, s));
            };
            return std::vector<BoundOutput>{{c.name(), declared.name, &declared, std::move(calc)}};
        });
}

template <class C, class Names, class F>
OutputInfo& OutputTable::addFamily(std::string pattern, std::string unit, OutputStage stage,
                                   std::string doc, Names names, F f) {
    using Handle = decltype(std::declval<const C&>().bind(std::declval<const Model&>()));
    using Value = std::invoke_result_t<F, const Handle&, int, const SimTK::State&>;
    OutputInfo info{std::move(pattern), detail::outputTypeOf<Value>(), std::move(unit), stage,
                    std::move(doc)};
    return add(std::move(info), [names, f](const Component& c, const Model& model,
                                           const OutputInfo& declared) {
        const C& typed = static_cast<const C&>(c);
        const Handle h = typed.bind(model);
        std::vector<BoundOutput> bound;
        const std::vector<std::string> members = names(typed, model);
        for (int i = 0; i < int(members.size()); ++i) {
            OutputFunction calc = [h, f, i](const SimTK::State& s, double* out) {
                detail::storeOutput(out, f(h, i, s));
            };
            bound.push_back({c.name(), detail::fillPlaceholder(declared.name, members[i]),
                             &declared, std::move(calc)});
        }
        return bound;
    });
}

template <class C, class F>
OutputInfo& OutputTable::addPerCoordinate(std::string name, std::string unit, OutputStage stage,
                                          std::string doc, F f) {
    using Handle = decltype(std::declval<const C&>().bindCoordinate(std::declval<const Model&>(),
                                                                    std::string()));
    using Value = std::invoke_result_t<F, const Handle&, const SimTK::State&>;
    OutputInfo info{std::move(name), detail::outputTypeOf<Value>(),
                    std::move(unit), stage,
                    std::move(doc),  true};
    return add(std::move(info),
               [f](const Component& c, const Model& model, const OutputInfo& declared) {
                   std::vector<BoundOutput> bound;
                   for (const std::string& coordinate : c.providedCoordinates()) {
                       const Handle h = static_cast<const C&>(c).bindCoordinate(model, coordinate);
                       OutputFunction calc = [h, f](const SimTK::State& s, double* out) {
                           detail::storeOutput(out, f(h, s));
                       };
                       bound.push_back({coordinate, declared.name, &declared, std::move(calc)});
                   }
                   return bound;
               });
}

}  // namespace handexo
