#include "ExportFunctions.h"

namespace handexo::osimexport {

namespace {

OsimFunction unscaled(const FunctionSpec& f) {
    OsimFunction o;
    o.x = f.x;
    o.y = f.y;
    if (f.type == "constant") return OsimFunction::constant(f.value);
    if (f.type == "linear") return OsimFunction::linear(f.coefficients.at(0), f.coefficients.at(1));
    if (f.type == "polynomial") {
        o.type = OsimFunctionType::PolynomialFunction;
        o.coefficients = f.coefficients;
    } else if (f.type == "simm_spline") {
        o.type = OsimFunctionType::SimmSpline;
    } else if (f.type == "gcv_spline") {
        o.type = OsimFunctionType::GCVSpline;
        o.half_order = f.half_order;
    } else {
        o.type = OsimFunctionType::PiecewiseLinearFunction;
    }
    return o;
}

}  // namespace

OsimFunction exportFunction(const FunctionSpec& f) {
    OsimFunction o = unscaled(f);
    if (f.scale == 1) return o;
    OsimFunction m;
    m.type = OsimFunctionType::MultiplierFunction;
    m.scale = f.scale;
    m.function = {o};
    return m;
}

}  // namespace handexo::osimexport
