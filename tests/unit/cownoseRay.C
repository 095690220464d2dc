/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    cownoseRay: sections are circular arcs of the right length, tip angle,
    small-curvature limit, wave speed, analytic velocity, thickness, mirror
    and per-fin options, bad input.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "mathematicalConstants.H"

#include <cmath>
#include <vector>

using namespace Foam;
using constant::mathematical::pi;

namespace
{

// Book reference fin, with a central body of half-width 0.05
const scalar Lc = 0.5;
const scalar Ls = 0.35;
const scalar Nc = 0.4;
const scalar thetaMax = 65*pi/180;
const scalar f = 1.04;
const scalar rootOffset = 0.05;
const scalar Phi = 2*pi*Nc/Lc;
const scalar w = 2*pi*f;

const std::string fin =
    "type cownoseRay; frequency 1.04; chordLength 0.5; span 0.35;"
    "chordWaves 0.4; thetaMax 65; rootOffset 0.05;";

//- Section curvature of doc/kinematics.md, full amplitude, right fin
scalar curvature(const scalar xi, const scalar t)
{
    return thetaMax*std::sin(Phi*xi - w*t)/Ls;
}

pointField toField(const std::vector<point>& pts)
{
    pointField X(pts.size());
    forAll(X, i)
    {
        X[i] = pts[i];
    }
    return X;
}

//- Points on both fins, in the body, beyond the tip, off the mid-surface
pointField finPoints()
{
    std::vector<point> pts;
    for (const scalar xi : {-0.05, 0.0, 0.13, 0.26, 0.41, 0.5})
    {
        for (const scalar eta : {0.0, 0.03, 0.06, 0.2, 0.4, 0.55})
        {
            for (const scalar zeta : {-0.01, 0.0, 0.004})
            {
                pts.push_back(point(xi, eta, zeta));
                pts.push_back(point(xi, -eta, zeta));
            }
        }
    }
    return toField(pts);
}

pointField mirrored(const pointField& X)
{
    pointField Y(X);
    Y.replace(vector::Y, -X.component(vector::Y));
    return Y;
}

}


TEST_CASE("cownoseRay: sections are circular arcs of unchanged length", "[cownoseRay]")
{
    auto k = swimTest::model(fin);

    for (const scalar t : {0.1, 0.37, 0.8})
    {
        for (const scalar xi : {0.03, 0.21, 0.33, 0.44})
        {
            const scalar kappa = curvature(xi, t);
            if (std::abs(kappa*Ls) < 0.2)
            {
                continue;
            }

            // Beyond the tip (s = 0.5 > Ls) the same arc continues
            for (const scalar s : {0.05, 0.2, 0.35, 0.5})
            {
                const pointField X(1, point(xi, rootOffset + s, 0));
                const point x = X[0] + k->displacement(X, t)()[0];

                // Circle of radius 1/kappa tangent to the root line
                const vector2D centre(rootOffset, 1/kappa);
                const vector2D toRoot = vector2D(rootOffset, 0) - centre;
                const vector2D toPoint = vector2D(x.y(), x.z()) - centre;

                CHECK(x.x() == xi);
                CHECK
                (
                    std::hypot(toPoint.x(), toPoint.y())*std::abs(kappa)
                 == Approx(1).epsilon(1e-12)
                );

                const scalar arcAngle = std::atan2
                (
                    toRoot.x()*toPoint.y() - toRoot.y()*toPoint.x(),
                    toRoot.x()*toPoint.x() + toRoot.y()*toPoint.y()
                );
                CHECK(arcAngle/kappa == Approx(s).epsilon(1e-12));
            }
        }
    }
}


TEST_CASE("cownoseRay: tip angle is thetaMax sin(Phi xi - omega t)", "[cownoseRay]")
{
    auto k = swimTest::model(fin);
    const scalar h = 1e-3;

    for (const scalar t : {0.0, 0.22, 0.6})
    {
        for (const scalar xi : {0.0, 0.17, 0.38, 0.5})
        {
            for (const scalar side : {1.0, -1.0})
            {
                // The tip's normal, from the points above and below it
                const pointField X
                ({
                    point(xi, side*(rootOffset + Ls), h),
                    point(xi, side*(rootOffset + Ls), -h)
                });
                const pointField x(X + k->displacement(X, t));
                const vector n = (x[0] - x[1])/(2*h);

                const scalar tipAngle = std::atan2(-side*n.y(), n.z());
                CHECK
                (
                    tipAngle
                 == Approx(thetaMax*std::sin(Phi*xi - w*t)).margin(1e-12)
                );
            }
        }
    }
}


TEST_CASE("cownoseRay: no precision loss as the curvature vanishes", "[cownoseRay]")
{
    auto k = swimTest::model(fin);
    const scalar s = 0.3;

    // Displacement and velocity at t = 0 from the Taylor series in
    // x = kappa s, truncated far below round-off for |x| < 1e-7
    for (const scalar sinPhase : {1e-8, 1e-12, 0.0})
    {
        const scalar xi = std::asin(sinPhase)/Phi;
        const scalar kappa = thetaMax*std::sin(Phi*xi)/Ls;
        const scalar kappaDot = -thetaMax*w*std::cos(Phi*xi)/Ls;
        const scalar x = kappa*s;

        for (const scalar zeta : {0.0, 0.004})
        {
            const pointField X(1, point(xi, rootOffset + s, zeta));
            vectorField d, v;
            k->evaluate(X, 0, d, v);

            const vector dSeries
            (
                0,
                -s*x*x/6 - zeta*x,
                s*x/2 - zeta*x*x/2
            );
            const vector vSeries
            (
                0,
                kappaDot*(-s*s*x/3 - zeta*s*(1 - x*x/2)),
                kappaDot*(s*s*(0.5 - x*x/8) - zeta*s*x)
            );

            INFO("sin(phase) = " << sinPhase << ", zeta = " << zeta);
            for (direction c = 1; c < 3; ++c)
            {
                CHECK(std::isfinite(d[0][c]));
                CHECK(std::isfinite(v[0][c]));
                CHECK(d[0][c] == Approx(dSeries[c]).epsilon(1e-13).margin(0));
                CHECK(v[0][c] == Approx(vSeries[c]).epsilon(1e-13).margin(0));
            }
            CHECK(d[0].x() == 0);
        }
    }
}


TEST_CASE("cownoseRay: closed forms on both sides of the series switch", "[cownoseRay]")
{
    auto k = swimTest::model(fin);
    const long double s = 0.35L;

    // Bending angles x = kappa s from 0.05 to 1.1 rad; closed forms in long
    // double (64-bit mantissa) are accurate far beyond double there
    for (const scalar sinPhase : {0.044, 0.3, 0.6, 0.8, 0.88, 0.95, 0.97})
    {
        const scalar xi = std::asin(sinPhase)/Phi;
        const scalar zeta = 0.004;
        const pointField X(1, point(xi, rootOffset + s, zeta));
        vectorField d, v;
        k->evaluate(X, 0, d, v);

        const long double kappa = thetaMax*std::sin(Phi*xi)/Ls;
        const long double kappaDot = -thetaMax*w*std::cos(Phi*xi)/Ls;
        const long double x = kappa*s;
        const long double z = zeta;

        const long double dOut = std::sin(x)/kappa - s - z*std::sin(x);
        const long double dUp = (1 - std::cos(x))/kappa + z*(std::cos(x) - 1);
        const long double vOut =
            kappaDot
           *((s*std::cos(x)*kappa - std::sin(x))/(kappa*kappa)
           - z*s*std::cos(x));
        const long double vUp =
            kappaDot
           *((s*std::sin(x)*kappa - (1 - std::cos(x)))/(kappa*kappa)
           - z*s*std::sin(x));

        INFO("x = " << double(x));
        CHECK(d[0].y() == Approx(double(dOut)).epsilon(1e-13));
        CHECK(d[0].z() == Approx(double(dUp)).epsilon(1e-13));
        CHECK(v[0].y() == Approx(double(vOut)).epsilon(1e-13));
        CHECK(v[0].z() == Approx(double(vUp)).epsilon(1e-13));
    }
}


TEST_CASE("cownoseRay: the wave travels tail-ward at c = f lambda", "[cownoseRay]")
{
    const scalar c = f*Lc/Nc;
    const scalar dt = 0.05;
    const pointField X(finPoints());

    for (const scalar direction : {1.0, -1.0})
    {
        auto k = swimTest::model
        (
            fin
          + "rightFin { waveDirection " + std::to_string(int(direction)) + "; }"
          + "leftFin { waveDirection " + std::to_string(int(direction)) + "; }"
        );

        // Pattern at t + dt, shifted by c dt along the wave direction
        pointField Xshift(X);
        Xshift.replace(vector::X, X.component(vector::X) + direction*c*dt);

        for (const scalar t : {0.0, 0.29})
        {
            const vectorField d0(k->displacement(X, t));
            const vectorField d1(k->displacement(Xshift, t + dt));
            INFO("waveDirection " << direction << ", t = " << t);
            CHECK(swimTest::maxDiff(d0, d1) < 1e-13);
            CHECK(max(mag(d0)) > 0.05);
        }
    }
}


TEST_CASE("cownoseRay: analytic velocity equals the time derivative", "[cownoseRay]")
{
    auto k = swimTest::model(fin + "ramp { type cosine; duration 0.7; }");
    const pointField X(finPoints());

    for (const scalar t : {0.05, 0.31, 0.55, 0.9})
    {
        vectorField d, v;
        k->evaluate(X, t, d, v);
        const vectorField vFD(swimTest::fdVelocity(*k, X, t, 1e-5));
        INFO("t = " << t);
        CHECK(swimTest::maxDiff(v, vFD) < 1e-7*max(mag(v)));
    }
}


TEST_CASE("cownoseRay: profile thickness is preserved", "[cownoseRay]")
{
    auto k = swimTest::model(fin);

    for (const scalar zeta : {0.005, 0.02})
    {
        for (const scalar t : {0.12, 0.47})
        {
            std::vector<point> upper, lower, middle;
            for (const scalar xi : {0.0, 0.1, 0.25, 0.4})
            {
                for (const scalar eta : {0.06, 0.15, 0.3, 0.4, 0.6})
                {
                    for (const scalar side : {1.0, -1.0})
                    {
                        upper.push_back(point(xi, side*eta, zeta));
                        lower.push_back(point(xi, side*eta, -zeta));
                        middle.push_back(point(xi, side*eta, 0));
                    }
                }
            }
            const pointField Xu(toField(upper));
            const pointField Xl(toField(lower));
            const pointField Xm(toField(middle));

            const pointField xu(Xu + k->displacement(Xu, t));
            const pointField xl(Xl + k->displacement(Xl, t));
            const pointField xm(Xm + k->displacement(Xm, t));

            // 2 zeta apart, on both sides of the deformed mid-surface point
            CHECK(max(mag(mag(xu - xl) - 2*zeta)) < 1e-14);
            CHECK(swimTest::maxDiff(0.5*(xu + xl), xm) < 1e-14);
        }
    }
}


TEST_CASE("cownoseRay: left fin mirrors the right one, per-fin phase", "[cownoseRay]")
{
    const pointField X(finPoints());
    const pointField Xm(mirrored(X));
    const scalar t = 0.33;

    SECTION("same wave on both fins: mirror image in eta")
    {
        auto k = swimTest::model(fin);
        vectorField d, v, dm, vm;
        k->evaluate(X, t, d, v);
        k->evaluate(Xm, t, dm, vm);

        CHECK(swimTest::maxDiff(dm, mirrored(d)) == 0);
        CHECK(swimTest::maxDiff(vm, mirrored(v)) == 0);
        CHECK(max(mag(d)) > 0.05);
    }

    SECTION("central body does not move")
    {
        auto k = swimTest::model(fin);
        const pointField body
        ({
            point(0.2, 0, 0.01), point(0.3, 0.05, 0), point(0.1, -0.05, -0.02)
        });
        vectorField d, v;
        k->evaluate(body, t, d, v);
        CHECK(max(mag(d)) == 0);
        CHECK(max(mag(v)) == 0);
    }

    SECTION("left fin lagging by 90 degrees")
    {
        auto ref = swimTest::model(fin);
        auto k = swimTest::model(fin + "leftFin { phase 90; }");

        // Left at t is the mirrored right fin at t - (pi/2)/omega
        const pointField Xr({point(0.2, 0.3, 0.003), point(0.45, 0.1, -0.01)});
        const pointField Xlft(mirrored(Xr));
        const vectorField dLeft(k->displacement(Xlft, t));
        const vectorField dRight(ref->displacement(Xr, t - 0.5*pi/w));
        CHECK(swimTest::maxDiff(dLeft, mirrored(dRight)) < 1e-14);

        // The right fin keeps the reference wave
        const vectorField dRight0(k->displacement(Xr, t));
        CHECK(swimTest::maxDiff(dRight0, ref->displacement(Xr, t)) == 0);
        CHECK(mag(dLeft[0] - mirrored(dRight0)[0]) > 0.01);
    }

    SECTION("opposite wave directions for turning")
    {
        auto k = swimTest::model(fin + "leftFin { waveDirection -1; }");

        // Left fin at xi is the mirrored right fin at -xi
        for (const scalar xi : {0.1, 0.25, 0.45})
        {
            const pointField Xr(1, point(-xi, 0.3, 0.003));
            const pointField Xlft(1, point(xi, -0.3, 0.003));
            const vector dLeft = k->displacement(Xlft, t)()[0];
            const vector dRight = k->displacement(Xr, t)()[0];
            CHECK(mag(dLeft - vector(dRight.x(), -dRight.y(), dRight.z())) < 1e-14);
        }
    }
}


TEST_CASE("cownoseRay: bad input names the keyword", "[cownoseRay][input]")
{
    const std::string base =
        "type cownoseRay; frequency 1.04; chordLength 0.5; span 0.35;"
        "chordWaves 0.4;";

    for (const std::string theta : {"0", "180"})
    {
        const std::string msg = swimTest::fatalMessage([&]
        {
            swimTest::model(base + "thetaMax " + theta + ";");
        });
        INFO(msg);
        CHECK(msg.find("thetaMax") != std::string::npos);
        CHECK(msg.find("(0, 180)") != std::string::npos);
    }

    const std::string msgF = swimTest::fatalMessage([]
    {
        swimTest::model
        (
            "type cownoseRay; frequency -1; chordLength 0.5; span 0.35;"
            "chordWaves 0.4; thetaMax 65;"
        );
    });
    CHECK(msgF.find("frequency") != std::string::npos);

    const std::string msgC = swimTest::fatalMessage([]
    {
        swimTest::model
        (
            "type cownoseRay; frequency 1; span 0.35; chordWaves 0.4;"
            "thetaMax 65;"
        );
    });
    CHECK(msgC.find("chordLength") != std::string::npos);

    const std::string msgW = swimTest::fatalMessage([&]
    {
        swimTest::model(base + "thetaMax 65; leftFin { waveDirection 0; }");
    });
    CHECK(msgW.find("waveDirection") != std::string::npos);

    CHECK(swimTest::model(base + "thetaMax 65;")->length() == 0.5);
    CHECK
    (
        swimTest::model(base + "thetaMax 65; bodyLength 0.58;")->length()
     == 0.58
    );
}
