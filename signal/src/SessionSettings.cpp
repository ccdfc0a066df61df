#include "handexo/signal/SessionSettings.h"

#include <cctype>
#include <filesystem>

#include "Format.h"
#include "handexo/base/PhysicalLimits.h"
#include "handexo/base/XmlModel.h"

namespace handexo::signal {

namespace {

std::shared_ptr<const AttributeTable> sessionAttributes() {
    using S = SessionSpec;
    auto t = AttributeTable::forRecord<S>();
    t->text("device", &S::device).doc("device file: time, motor position, force (.csv .sto .mat)");
    t->text("emg", &S::emg).doc("EMG file: time and one column per muscle; empty for none");
    t->text("time_column", &S::time_column).doc("device file column of the time, s");
    t->text("position_column", &S::position_column).doc("device file column of the motor position");
    t->text("position_unit", &S::position_unit)
        .choices({"rad", "deg", "ticks"})
        .doc("unit of the motor position (ticks: raw encoder counts)");
    t->integer("ticks_per_revolution", &S::ticks_per_revolution)
        .bounds(Bounds::closed(1, 1e9))
        .doc("encoder ticks per revolution, for position_unit=ticks");
    t->text("force_x_column", &S::force_x_column).doc("device file column of force x, N");
    t->text("force_y_column", &S::force_y_column).doc("device file column of force y, N");
    t->text("force_z_column", &S::force_z_column).doc("device file column of force z, N");
    t->text("emg_time_column", &S::emg_time_column).doc("EMG file column of the time, s");
    t->text("emg_channels", &S::emg_channels)
        .doc("EMG channels NAME or NAME=COLUMN, space-separated; empty: all but time");
    t->real("device_rate", &S::device_rate)
        .unit("Hz")
        .bounds(Bounds::positiveUpTo(limits::kRate))
        .doc("nominal sample rate of the device file");
    t->real("emg_rate", &S::emg_rate)
        .unit("Hz")
        .bounds(Bounds::positiveUpTo(limits::kRate))
        .doc("nominal sample rate of the EMG file");
    t->real("rate_tolerance", &S::rate_tolerance)
        .bounds(Bounds::closed(0, 1))
        .doc("accepted relative deviation of the device file's mean rate from device_rate");
    t->real("emg_rate_tolerance", &S::emg_rate_tolerance)
        .bounds(Bounds::closed(0, 1))
        .doc("accepted relative deviation of the EMG file's mean rate from emg_rate");
    t->text("extension_at", &S::extension_at)
        .choices({"min", "max"})
        .doc("full extension is the minimum or the maximum of the motor position");
    return t;
}

std::shared_ptr<const AttributeTable> processingAttributes() {
    using P = ProcessingSpec;
    auto t = AttributeTable::forRecord<P>();
    t->real("rate", &P::rate)
        .unit("Hz")
        .bounds(Bounds::positiveUpTo(limits::kRate))
        .doc("common uniform rate");
    t->integer("position_order", &P::position_order)
        .bounds(Bounds::closed(1, 12))
        .doc("Butterworth order of the motor position low-pass");
    t->real("position_cutoff", &P::position_cutoff)
        .unit("Hz")
        .bounds(Bounds::positiveUpTo(limits::kRate))
        .doc("cutoff of the motor position low-pass");
    t->integer("force_order", &P::force_order)
        .bounds(Bounds::closed(1, 12))
        .doc("Butterworth order of the force low-pass");
    t->real("force_cutoff", &P::force_cutoff)
        .unit("Hz")
        .bounds(Bounds::positiveUpTo(limits::kRate))
        .doc("cutoff of the force low-pass");
    t->text("bias", &P::bias)
        .choices({"mean", "given", "none"})
        .doc("force bias: mean of the first bias_samples, the given bias_x/y/z, or none");
    t->integer("bias_samples", &P::bias_samples)
        .bounds(Bounds::closed(1, 1e8))
        .doc("device samples averaged for the force bias");
    t->real("bias_x", &P::bias_x)
        .unit("N")
        .bounds(Bounds::within(limits::kForce))
        .doc("force x bias when bias=given");
    t->real("bias_y", &P::bias_y)
        .unit("N")
        .bounds(Bounds::within(limits::kForce))
        .doc("force y bias when bias=given");
    t->real("bias_z", &P::bias_z)
        .unit("N")
        .bounds(Bounds::within(limits::kForce))
        .doc("force z bias when bias=given");
    t->integer("emg_highpass_order", &P::emg_highpass_order)
        .bounds(Bounds::closed(1, 12))
        .doc("Butterworth order of the EMG high-pass");
    t->real("emg_highpass", &P::emg_highpass)
        .unit("Hz")
        .bounds(Bounds::positiveUpTo(limits::kRate))
        .doc("cutoff of the EMG high-pass");
    t->integer("emg_lowpass_order", &P::emg_lowpass_order)
        .bounds(Bounds::closed(1, 12))
        .doc("Butterworth order of the EMG low-pass");
    t->real("emg_lowpass", &P::emg_lowpass)
        .unit("Hz")
        .bounds(Bounds::positiveUpTo(limits::kRate))
        .doc("cutoff of the EMG low-pass (below half the EMG rate)");
    t->integer("rms_window", &P::rms_window)
        .bounds(Bounds::closed(1, 1e6))
        .doc("samples of the moving RMS envelope at `rate`");
    t->text("normalise_to", &P::normalise_to)
        .doc("EMG channel whose cycle-mean envelope maximum becomes 1; empty: no normalisation");
    t->real("peak_distance", &P::peak_distance)
        .unit("s")
        .bounds(Bounds::positiveUpTo(limits::kTime))
        .doc("shortest time between two detected full extensions");
    t->angle("peak_prominence", &P::peak_prominence)
        .bounds(Bounds::nonNegative())
        .doc("smallest prominence of a full extension in the filtered motor position");
    t->real("max_duration_deviation", &P::max_duration_deviation)
        .bounds(Bounds::positive())
        .doc(
            "a cycle whose duration differs from the median by more than this fraction is "
            "rejected");
    t->integer("cycle_points", &P::cycle_points)
        .bounds(Bounds::closed(2, 100000))
        .doc("points of a time-normalised cycle");
    t->text("padding", &P::padding)
        .choices({"matlab", "scipy"})
        .doc("filtfilt edge padding: matlab 3*(nfilt-1) or scipy 3*nfilt samples");
    t->text("force_axis", &P::force_axis)
        .choices({"x", "y", "z"})
        .doc("force component of the summary's peak flexion and extension force");
    return t;
}

template <class S>
ComponentType typeOf(std::string doc, std::shared_ptr<const AttributeTable> table) {
    ComponentType t;
    t.tag = S::kTypeName;
    t.doc = std::move(doc);
    t.attributes = std::move(table);
    t.makeSpec = [] { return std::make_unique<S>(); };
    // settings only: never built into a simulated model
    t.build = [](const ComponentSpec&) -> std::unique_ptr<Component> { return nullptr; };
    return t;
}

}  // namespace

void registerSessionTypes(Registry& registry) {
    registry.add(
        typeOf<SessionSpec>("a recorded session: its files and column names", sessionAttributes()));
    registry.add(typeOf<ProcessingSpec>("processing of a session (paper section 3.1)",
                                        processingAttributes()));
}

const Registry& sessionRegistry() {
    static const Registry r = [] {
        Registry registry;
        registerSessionTypes(registry);
        return registry;
    }();
    return r;
}

std::string SessionSettings::resolve(const std::string& file) const {
    if (file.empty() || baseDir.empty() || std::filesystem::path(file).is_absolute()) return file;
    return (std::filesystem::path(baseDir) / file).lexically_normal().string();
}

ModelSpec defaultSessionSpec() {
    ModelSpec spec;
    SessionSpec s;
    s.name = "session";
    spec.add(s);
    ProcessingSpec p;
    p.name = "processing";
    spec.add(p);
    return spec;
}

namespace {
ModelSpec sessionSpecOf(const ModelSpec& spec, const std::string& path) {
    ModelSpec out = defaultSessionSpec();
    out.sourceFile = path;
    Diagnostics diagnostics;
    bool seen[2] = {false, false};
    for (std::size_t i = 0; i < spec.size(); ++i) {
        const ComponentSpec& c = spec.at(i);
        const int k = c.typeName() == SessionSpec::kTypeName ? 0 : 1;
        if (seen[k]) {
            diagnostics.error(c.where, c.typeName(), c.name,
                              "a session file holds one <" + c.typeName() + ">");
            continue;
        }
        seen[k] = true;
        if (k == 0)
            static_cast<SessionSpec&>(out.upd(0)) = static_cast<const SessionSpec&>(c);
        else
            static_cast<ProcessingSpec&>(out.upd(1)) = static_cast<const ProcessingSpec&>(c);
    }
    diagnostics.throwIfErrors();
    return out;
}
}  // namespace

ModelSpec readSessionSpec(const std::string& path) {
    return sessionSpecOf(readModelFile(path, sessionRegistry()), path);
}

ModelSpec readSessionString(const std::string& xml, const std::string& fileName) {
    return sessionSpecOf(readModelString(xml, sessionRegistry(), fileName), fileName);
}

ComponentSpec* findSessionElement(ModelSpec& spec, const std::string& key) {
    for (std::size_t i = 0; i < spec.size(); ++i) {
        ComponentSpec& c = spec.upd(i);
        std::string type = c.typeName();
        for (auto& ch : type) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        if (key == type || key == c.name) return &c;
    }
    return nullptr;
}

SessionSettings sessionSettings(const ModelSpec& spec) {
    SessionSettings s;
    for (std::size_t i = 0; i < spec.size(); ++i) {
        if (auto* session = dynamic_cast<const SessionSpec*>(&spec.at(i))) s.session = *session;
        if (auto* p = dynamic_cast<const ProcessingSpec*>(&spec.at(i))) s.processing = *p;
    }
    if (!spec.sourceFile.empty())
        s.baseDir = std::filesystem::path(spec.sourceFile).parent_path().string();
    const ProcessingSpec& p = s.processing;
    Diagnostics d;
    auto nyquist = [&](double cutoff, double rate, const std::string& what,
                       const std::string& rateName) {
        if (cutoff >= rate / 2)
            d.error(p.where, ProcessingSpec::kTypeName, p.name,
                    what + " (" + detail::num(cutoff) + " Hz) must be below half the " + rateName +
                        " (" + detail::num(rate / 2) + " Hz)");
    };
    nyquist(p.position_cutoff, p.rate, "position_cutoff", "rate");
    nyquist(p.force_cutoff, p.rate, "force_cutoff", "rate");
    nyquist(p.emg_lowpass, s.session.emg_rate, "emg_lowpass", "Session emg_rate");
    nyquist(p.emg_highpass, s.session.emg_rate, "emg_highpass", "Session emg_rate");
    if (p.emg_highpass >= p.emg_lowpass)
        d.error(p.where, ProcessingSpec::kTypeName, p.name,
                "emg_highpass must be below emg_lowpass");
    d.throwIfErrors();
    return s;
}

}  // namespace handexo::signal
