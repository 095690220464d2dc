/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    inputBlend: the Hermite's closed forms; value and rate continuous at
    the start and the end; never past the target nor the bound where the
    Hermite alone would overshoot; the rate against finite differences and
    the integral against quadrature in each of its three shapes. And
    through controlledGait: a controller lowering the frequency to its
    limit fast does not take the applied frequency below it.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "inputBlend.H"
#include "cubicHermite.H"

#include <algorithm>
#include <cmath>

using namespace Foam;

namespace
{

//- Composite Simpson's rule of the blend's value over [0, tau]
scalar simpson(const inputBlend& b, const scalar tau, const label n = 20000)
{
    const scalar h = tau/n;
    scalar sum = b.value(0) + b.value(tau);
    for (label i = 1; i < n; ++i)
    {
        sum += (i % 2 ? 4 : 2)*b.value(i*h);
    }
    return sum*h/3;
}

//- Rate against central differences, integral against quadrature, value
//  and rate continuous at both ends, over [0, 1.5 duration]
void checkShape(const inputBlend& b, const scalar v0, const scalar m0)
{
    CHECK(b.value(0) == Approx(v0).margin(1e-15));
    CHECK(b.rate(0) == Approx(m0).margin(1e-12));
    const scalar D = b.duration();
    CHECK(std::abs(b.value(D*(1 - 1e-9)) - b.target()) < 1e-9);
    CHECK(std::abs(b.rate(D*(1 - 1e-9))) < 1e-6*(std::abs(m0) + 1));
    CHECK(b.value(1.5*D) == b.target());
    CHECK(b.rate(1.5*D) == 0);

    const scalar h = 1e-6*D;
    for (const scalar f : {0.05, 0.3, 0.52, 0.77, 0.95})
    {
        const scalar t = f*D;
        const scalar fd = (b.value(t + h) - b.value(t - h))/(2*h);
        INFO("tau/duration = " << f);
        CHECK(std::abs(b.rate(t) - fd) < 1e-6*(std::abs(m0) + 1));
    }
    for (const scalar f : {0.2, 0.6, 1.0, 1.5})
    {
        INFO("integral to tau/duration = " << f);
        CHECK(std::abs(b.integral(f*D) - simpson(b, f*D)) < 1e-11);
    }
}

//- Extremes of the value over [0, duration], sampled finely
std::pair<scalar, scalar> range(const inputBlend& b)
{
    scalar lo = b.value(0), hi = lo;
    for (label i = 0; i <= 10000; ++i)
    {
        const scalar v = b.value(i*b.duration()/10000);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    return {lo, hi};
}

//- The plain cubic Hermite from (v0, m0) to (v1, 0) over T at s
scalar hermite
(
    const scalar v0, const scalar m0, const scalar v1, const scalar T,
    const scalar s
)
{
    return cubicHermite(s).value({v0, m0, v1, 0}, T);
}

}


TEST_CASE("inputBlend: from rest, the Hermite's closed forms", "[control]")
{
    const inputBlend b(2, 0, 3, 0.125, 2);
    CHECK(b.duration() == 0.125);
    CHECK(b.value(0.0625) == Approx(2.5).epsilon(1e-15));
    // int_0^T = T (v0 + v1)/2; beyond the end v1 per second
    CHECK(b.integral(0.125) == Approx(0.125*2.5).epsilon(1e-15));
    CHECK(b.integral(0.625) == Approx(0.125*2.5 + 0.5*3).epsilon(1e-15));
    checkShape(b, 2, 0);
}


TEST_CASE("inputBlend: a fast arrival does not pass the target", "[control]")
{
    // alpha = m0 T/(v1 - v0) = 8: the Hermite alone passes the target by
    // about 0.17 of the step
    const scalar v0 = 1, m0 = -4, v1 = 0.9, T = 0.2;
    scalar hermiteLow = v0;
    for (label i = 0; i <= 1000; ++i)
    {
        hermiteLow = std::min(hermiteLow, hermite(v0, m0, v1, T, i/1000.0));
    }
    CHECK(hermiteLow < v1 - 0.01);

    const inputBlend b(v0, m0, v1, T, v1);
    const auto [lo, hi] = range(b);
    CHECK(lo >= v1 - 1e-15);
    CHECK(hi <= v0 + 1e-15);
    checkShape(b, v0, m0);

    // alpha <= 3: the Hermite itself
    const inputBlend slow(v0, -1, 0.7, T, 0.7);
    for (const scalar s : {0.1, 0.4, 0.9})
    {
        CHECK(slow.value(s*T) == Approx(hermite(v0, -1, 0.7, T, s)).epsilon(1e-15));
    }
    checkShape(slow, v0, -1);
}


TEST_CASE("inputBlend: moving away, it stops before the bound", "[control]")
{
    // Falling at 3/s towards 0.95 when the target is raised to 1.2: it
    // stops at 0.95 at the latest (unbounded it would reach 1 - 3 T/3 =
    // 0.8), then rises to the target
    const scalar v0 = 1, m0 = -3, v1 = 1.2, T = 0.2;
    const inputBlend b(v0, m0, v1, T, 0.95);
    CHECK(b.duration() == Approx(T + 3*0.05/3).epsilon(1e-14));
    CHECK(b.heading(0.01) == Approx(0.95).epsilon(1e-15));
    CHECK(b.heading(0.06) == v1);
    const auto [lo, hi] = range(b);
    CHECK(lo >= 0.95 - 1e-15);
    CHECK(lo <= 0.95 + 1e-9);
    CHECK(hi <= v1 + 1e-15);
    checkShape(b, v0, m0);

    // The bound far away: the stop takes the blend time
    const inputBlend far(v0, m0, v1, T, 0);
    CHECK(far.duration() == Approx(2*T).epsilon(1e-15));
    CHECK(range(far).first == Approx(v0 + m0*T/3).epsilon(1e-9));
    checkShape(far, v0, m0);

    // Back to the same value: a stop and a return
    const inputBlend same(v0, m0, v0, T, 0.9);
    CHECK(range(same).first >= 0.9 - 1e-15);
    checkShape(same, v0, m0);
}


TEST_CASE("controlledGait: a fast controller does not take the frequency below its limit", "[control]")
{
    // A controller at 1 Hz asks for 0.7 Hz, then, with the frequency
    // falling fastest, for its lower limit 0.85 Hz just below the value
    // reached: the applied frequency stays >= 0.85 Hz (the Hermite from
    // the current rate went to 0.809 Hz), its phase continuous
    autoPtr<swimmerKinematics> k
    (
        swimTest::model
        (
            "type travellingWave; length 0.3; wavelength 0.285; frequency 1;"
            "envelope polynomial ((0.02 0) (-0.08 1) (0.16 2));"
            "gait { blend 0.25; }"
        )
    );
    controlledGait& g = k->gait();
    g.setTarget(0, {0.7, 1, 0});
    const scalar t1 = 0.1;
    const scalar f1 = g.values(t1).frequency;
    REQUIRE(f1 > 0.85);
    REQUIRE(g.rates(t1).frequency < -1);
    const scalar phase = g.phase(t1);
    g.setTarget(t1, {0.85, 1, 0});
    CHECK(g.phase(t1) == Approx(phase).epsilon(1e-15));
    scalar low = f1;
    for (label i = 0; i <= 4000; ++i)
    {
        low = std::min(low, g.values(t1 + i*1e-4).frequency);
    }
    INFO("lowest applied frequency " << low);
    CHECK(low >= 0.85 - 1e-14);
    CHECK(g.values(t1 + 0.4).frequency == 0.85);
}


// ************************************************************************* //
