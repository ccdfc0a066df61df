#include "ImportFunctions.h"

#include "handexo/base/Diagnostics.h"
#include "handexo/base/Table.h"

namespace handexo::osimport {

namespace {

[[noreturn]] void refuse(const OsimFunction& f, const std::string& user, const std::string& why) {
    const std::string type = f.typeAsRead.empty() ? osimFunctionTypeName(f.type) : f.typeAsRead;
    throw InputError(f.where, type, "", "the function of " + user + ": " + why);
}

FunctionSpec knots(const char* type, const OsimFunction& f) {
    FunctionSpec s;
    s.type = type;
    s.x = f.x;
    s.y = f.y;
    return s;
}

}  // namespace

FunctionSpec importFunction(const OsimFunction& f, const std::string& user) {
    const std::string problem = checkOsimFunction(f);
    if (!problem.empty()) refuse(f, user, problem);
    FunctionSpec s;
    switch (f.type) {
        case OsimFunctionType::Constant:
            s = FunctionSpec::constant(f.value);
            break;
        case OsimFunctionType::LinearFunction:
            s = FunctionSpec::linear(f.coefficients.at(0), f.coefficients.at(1));
            break;
        case OsimFunctionType::PolynomialFunction:
            s.type = "polynomial";
            s.coefficients = f.coefficients;
            break;
        case OsimFunctionType::SimmSpline:
            s = knots("simm_spline", f);
            break;
        case OsimFunctionType::GCVSpline:
            if (f.error_variance != 0)
                refuse(f, user,
                       "a GCVSpline with error_variance " + formatNumber(f.error_variance) +
                           " smooths its knots; handexo's gcv_spline interpolates (0 only)");
            s = knots("gcv_spline", f);
            s.half_order = f.half_order;
            break;
        case OsimFunctionType::PiecewiseLinearFunction:
            s = knots("piecewise_linear", f);
            break;
        case OsimFunctionType::MultiplierFunction:
            if (f.function.size() != 1) refuse(f, user, "a MultiplierFunction needs one function");
            s = importFunction(f.function.front(), user);
            s.scale *= f.scale;
            break;
    }
    s.where = f.where;
    return s;
}

}  // namespace handexo::osimport
