// A drop in uniaxial extensional flow u = k (x, -y/2, -z/2): Taylor's small-deformation steady
// state D = 3 (19 lambda + 16) / (32 (lambda + 1)) Ca, Ca = mu k a / gamma (the shear result
// (19 lambda + 16) / (16 (lambda + 1)) Ca with the strain eigenvalues k, -k/2 of this flow).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "axisym/capsule_model.hpp"
#include "common/time_integrators.hpp"

namespace bendcap::axisym {
namespace {

TEST(AxisymExtension, DropReachesTaylorSmallDeformation) {
  for (double lambda : {1.0, 5.0}) {
    Params p;
    p.shape.kind = ShapeKind::sphere;
    p.membrane.law = MembraneLawKind::none;
    p.membrane.surface_tension = 1.0;
    p.fluid.viscosity_ratio = lambda;
    p.flow.kind = FlowKind::uniaxial_extension;
    p.flow.rate = 2e-3;  // Ca = 2e-3
    p.discretization.elements = 24;
    const CapsuleModel model(p);
    Eigen::VectorXd y = model.initial_state();
    TimeStepper stepper(IntegratorKind::rk4);
    // Relaxation rate >= 0.166 (lambda = 5): t = 60 is 10 relaxation times.
    const double dt = 0.1;
    for (int s = 0; s < 600; ++s) stepper.advance(y, s * dt, dt, [&](double, const Eigen::VectorXd& st) { return model.velocity(st); });
    const ShapeDiagnostics d = model.diagnostics(y);
    const double theory = 3.0 * (19.0 * lambda + 16.0) / (32.0 * (lambda + 1.0)) * p.flow.rate;
    std::printf("    steady D = %.6e, Taylor %.6e (lambda = %g)\n", d.D, theory, lambda);
    EXPECT_GT(d.a, d.b);  // elongated along the extension axis
    // O(Ca) relative correction of the small-deformation theory: 1 %.
    EXPECT_NEAR(d.D / theory, 1.0, 1e-2) << "lambda = " << lambda << " D = " << d.D << " theory " << theory;
    EXPECT_LT(std::abs(d.volume / (4.0 * M_PI / 3.0) - 1.0), 1e-8);
  }
}

}  // namespace
}  // namespace bendcap::axisym
