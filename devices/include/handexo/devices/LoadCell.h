#pragma once
/// \file
/// The tri-axial load cell on the index ring (OptoForce OMD-20-FE-200N class): reads the force of
/// the finger on the ring in its own sensor frame.
///
/// \par Frames
/// F, the ring frame of the RingBushing it reads; C, the sensor frame, fixed to F with orientation
/// `orientation` (body-fixed x-y-z angles). Its z axis is perpendicular to the index part, along
/// the finger's motion: the paper's "Z force", positive when the finger pushes the ring into
/// flexion. A reading is f_C = R_FC^T f_F + bias + noise; the noise of sample k is a
/// deterministic function of (seed, k), so a run is repeatable and needs no generator state.

#include "handexo/base/Component.h"
#include "handexo/base/Output.h"
#include "handexo/devices/RingBushing.h"

namespace handexo {

struct LoadCellSpec : SpecOf<LoadCellSpec> {
    static constexpr const char* kTypeName = "LoadCell";
    std::string bushing;        ///< the RingBushing whose ring carries the sensor
    Vec3 orientation{0, 0, 0};  ///< R_FC, body-fixed x-y-z angles, rad
    Vec3 bias{0, 0, 0};         ///< N, added to every reading, in C
    Vec3 noise{0, 0, 0};        ///< standard deviation per axis, N, in C
    int seed = 1;               ///< noise seed
    double sample_rate = 155;   ///< Hz, the hardware loop's rate
};

class LoadCell : public ComponentOf<LoadCellSpec> {
public:
    using ComponentOf::ComponentOf;
    ComponentKind kind() const override { return ComponentKind::Marker; }
    void connect(ConnectContext& context) override;
    std::vector<std::string> requiredComponents() const override { return {spec().bushing}; }
    void addToSystem(SystemBuilder&) const override {}
    void describe(const Model& model, const SimTK::State& state,
                  nlohmann::json& out) const override;

    class Handle {
    public:
        /// The true force of the finger on the ring in the sensor frame, N (no bias or noise).
        Vec3 calcForce(const SimTK::State& state) const;
        /// The ring bushing's deflection (finger station relative to the ring centre) in the
        /// sensor frame, m.
        Vec3 calcDeflection(const SimTK::State& state) const;
        /// The force with the sensor's bias, N (what a noiseless sensor reports).
        Vec3 calcReadingWithoutNoise(const SimTK::State& state) const;
        /// Sample `sample` as the sensor reports it: force + bias + noise, N.
        Vec3 calcReading(const SimTK::State& state, long sample) const;
        /// The sample the sensor takes at the state's time: round(t * sample_rate).
        long sampleAt(const SimTK::State& state) const;
        /// The noise of sample `sample`, N (zero-mean Gaussian, fixed by the seed).
        Vec3 noiseOf(long sample) const;
        /// Centre of the ring carrying the sensor, in ground, m (Position).
        Vec3 ringCentreInGround(const SimTK::State& state) const {
            return m_bushing.ringCentreInGround(state);
        }
        /// A vector given in the sensor frame, expressed in ground (state realized to Position).
        Vec3 sensorToGround(const SimTK::State& state, const Vec3& v) const;
        double samplePeriod() const { return 1.0 / m_spec.sample_rate; }

    private:
        friend class LoadCell;
        Handle(RingBushing::Handle bushing, const LoadCellSpec& spec)
            : m_bushing(bushing), m_spec(spec) {}
        RingBushing::Handle m_bushing;
        LoadCellSpec m_spec;
    };
    Handle bind(const Model& model) const;
    Handle bind(const SystemBuilder& built) const;

    static std::shared_ptr<const AttributeTable> attributes();
    /// force, reading (with bias and noise), deflection; all in the sensor frame C.
    static std::shared_ptr<const OutputTable> outputs();

private:
    const RingBushing* m_bushing = nullptr;
};

}  // namespace handexo
