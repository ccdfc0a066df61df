// Example (d), a device component of one's own: a second force gauge, on any ring bushing
// (the thumb ring by default), with a calibration gain and bias and two declared outputs. It
// adds nothing to the Simbody system: it reads the ring's declared `force` output, resolved
// once when an output of it is bound.
//
//   <RingForceGauge name="thumb_gauge" bushing="thumb_ring" gain="1.02" bias="0 0 0.05"/>
//   outputs: thumb_gauge.reading (Vec3, N, ring frame) = gain * force + bias,
//            thumb_gauge.magnitude (N) = |reading|

#include <cmath>

#include "Examples.h"
#include "handexo/base/Registry.h"
#include "handexo/core/ModelOutputs.h"

namespace examples {

using namespace handexo;

struct RingForceGaugeSpec : SpecOf<RingForceGaugeSpec> {
    static constexpr const char* kTypeName = "RingForceGauge";
    std::string bushing = "thumb_ring";  ///< the RingBushing it measures
    double gain = 1;                     ///< calibration gain (-)
    Vec3 bias{0, 0, 0};                  ///< N, in the ring frame
};

class RingForceGauge : public ComponentOf<RingForceGaugeSpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Marker; }
    void connect(ConnectContext& context) override {
        const Component* ring = context.find(spec().bushing);
        if (!ring || ring->typeName() != "RingBushing")
            error(context.diagnostics(), "bushing '" + spec().bushing + "' names no RingBushing");
    }
    std::vector<std::string> requiredComponents() const override { return {spec().bushing}; }
    void addToSystem(SystemBuilder&) const override {}  // a sensor: nothing to simulate

    /// The gauge in a built model: the ring's force output, bound once.
    class Handle {
    public:
        Handle(BoundOutput force, const RingForceGaugeSpec& spec)
            : m_force(std::move(force)), m_spec(&spec) {}
        /// gain * force + bias, N, in the ring frame (State at Velocity).
        Vec3 calcReading(const SimTK::State& state) const {
            double f[3];
            m_force.calc(state, f);
            Vec3 r;
            for (int i = 0; i < 3; ++i) r[i] = m_spec->gain * f[i] + m_spec->bias[i];
            return r;
        }

    private:
        BoundOutput m_force;
        const RingForceGaugeSpec* m_spec;
    };
    Handle bind(const Model& model) const {
        return Handle(bindOutput(model, spec().bushing + ".force", location(), typeName(), name()),
                      spec());
    }

    static std::shared_ptr<const AttributeTable> attributes() {
        using S = RingForceGaugeSpec;
        auto t = AttributeTable::forRecord<S>();
        t->reference<S>("bushing", &S::bushing).refersTo("RingBushing").doc("the ring it measures");
        t->real<S>("gain", &S::gain).bounds(Bounds::positive()).doc("calibration gain");
        t->vec3<S>("bias", &S::bias).unit("N").doc("offset added in the ring frame");
        return t;
    }
    static std::shared_ptr<const OutputTable> outputs() {
        using S = SimTK::State;
        auto t = std::make_shared<OutputTable>();
        t->add<RingForceGauge>("reading", "N", OutputStage::Velocity,
                               "gain * ring force + bias, in the ring frame",
                               [](const Handle& h, const S& s) { return h.calcReading(s); });
        t->add<RingForceGauge>("magnitude", "N", OutputStage::Velocity, "|reading|",
                               [](const Handle& h, const S& s) {
                                   const Vec3 r = h.calcReading(s);
                                   return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
                               });
        return t;
    }
};

void registerRingForceGauge(Registry& registry) {
    registry.add<RingForceGaugeSpec, RingForceGauge>(
        "a second force gauge on a ring bushing, with gain and bias (example)",
        RingForceGauge::attributes(), RingForceGauge::outputs());
}

}  // namespace examples
