/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    ribbonFin: rigid ray rotation (ray length, thickness, angle), wave speed,
    swept area, analytic velocity, hull blending and continuity, bad input.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "ribbonFin.H"
#include "mathematicalConstants.H"
#include <cmath>

using namespace Foam;
using constant::mathematical::pi;

namespace
{

// Reference robot: Lf = 0.30 m, Hf = 0.077 m, thetaMax = 30 deg, Lf/lambda = 2
const scalar Lf = 0.30;
const scalar Hf = 0.077;
const scalar thetaMax = 30*pi/180;
const scalar lambda = Lf/2;
const scalar f = 2;
const scalar Hb = 0.25*Hf;

const std::string robot =
    "type ribbonFin; frequency 2; finLength 0.30; finHeight 0.077;"
    "thetaMax 30; finWaves 2;";

scalar thetaExact(const scalar xi, const scalar t)
{
    return thetaMax*std::sin(2*pi*(f*t - xi/lambda));
}

pointField deformed(const swimmerKinematics& k, const pointField& X, scalar t)
{
    return X + k.displacement(X, t);
}

//- Ray angle of a deformed point, measured from -zeta towards +eta
scalar rayAngle(const point& x)
{
    return std::atan2(x.y(), -x.z());
}

//- Points on the fin: along xi, down the rays, with thickness offsets
pointField finPoints()
{
    pointField X;
    for (label i = 0; i <= 16; ++i)
    {
        for (const scalar rho : {0.0, 0.3*Hf, Hf})
        {
            for (const scalar eta : {0.0, 0.002, -0.003})
            {
                X.append(point(i*Lf/16, eta, -rho));
            }
        }
    }
    return X;
}

const swimmerKinematicsModels::ribbonFin& asFin(const swimmerKinematics& k)
{
    return dynamic_cast<const swimmerKinematicsModels::ribbonFin&>(k);
}

}


TEST_CASE("ribbonFin: rays rotate rigidly about the base line", "[ribbonFin]")
{
    auto k = swimTest::model(robot);
    const pointField X(finPoints());

    for (const scalar t : {0.0, 0.07, 0.31})
    {
        const pointField x(deformed(*k, X, t));
        forAll(X, i)
        {
            const scalar rho = -X[i].z();
            const scalar eta = X[i].y();

            // Distance from the base line and xi unchanged
            CHECK(x[i].x() == X[i].x());
            CHECK
            (
                std::hypot(x[i].y(), x[i].z())
             == Approx(std::hypot(rho, eta)).margin(1e-12)
            );

            // Ray points: the angle is the travelling wave
            if (eta == 0 && rho > 0)
            {
                CHECK
                (
                    rayAngle(x[i])
                 == Approx(thetaExact(X[i].x(), t)).margin(1e-12)
                );
            }
        }

        // Thickness: the offset of a surface point from its ray point is
        // eta along the ray's normal
        // (section 5, rho = 0.3 Hf: eta = 0 and eta = 0.002)
        const point ray = x[9*5 + 3];
        const point side = x[9*5 + 4];
        const scalar theta = thetaExact(X[9*5 + 3].x(), t);
        const vector normal(0, std::cos(theta), std::sin(theta));
        CHECK(((side - ray) & normal) == Approx(0.002).margin(1e-15));
        CHECK(mag(side - ray) == Approx(0.002).margin(1e-15));
    }
}


TEST_CASE("ribbonFin: the wave travels at V = f lambda", "[ribbonFin]")
{
    auto k = swimTest::model(robot);
    const scalar V = asFin(*k).waveSpeed();
    CHECK(V == Approx(f*lambda).epsilon(1e-15));
    CHECK(asFin(*k).wavelength() == Approx(lambda).epsilon(1e-15));
    // The same through the base class (what swimmingPerformance asks)
    CHECK(k->waveSpeed() == V);

    // The angle at xi + V dt, t + dt equals the angle at xi, t
    const scalar t = 0.13, dt = 0.021;
    for (const scalar xi : {0.0, 0.05, 0.2})
    {
        const point a =
            deformed(*k, pointField(1, point(xi, 0, -Hf)), t)[0];
        const point b =
            deformed(*k, pointField(1, point(xi + V*dt, 0, -Hf)), t + dt)[0];
        CHECK(rayAngle(b) == Approx(rayAngle(a)).margin(1e-13));
    }
}


TEST_CASE("ribbonFin: swept area of the reference robot", "[ribbonFin]")
{
    auto k = swimTest::model(robot);
    const auto& fin = asFin(*k);

    // Ae = 2 Lf Hf sin(30 deg) = Lf Hf = 0.0231 m^2
    CHECK(fin.sweptArea() == Approx(0.0231).epsilon(1e-13));
    CHECK(fin.finLength() == Lf);
    CHECK(fin.finHeight() == Hf);
    CHECK(k->length() == Lf);

    auto withHull = swimTest::model(robot + "bodyLength 0.443;");
    CHECK(withHull->length() == 0.443);

    // The fin tip's excursion: chord 2 Hf sin(thetaMax)
    auto tip = swimTest::model(robot + "monitorPoints { tip (0.1 0 -0.077); }");
    CHECK(tip->excursion("tip") == Approx(2*Hf*std::sin(thetaMax)).epsilon(1e-5));
}


TEST_CASE("ribbonFin: analytic velocity equals the time derivative", "[ribbonFin]")
{
    auto k = swimTest::model(robot + "ramp { type cosine; duration 0.6; }");

    pointField X(finPoints());
    X.append(point(-0.02, 0.01, -0.03));
    X.append(point(Lf + 0.05, 0, -Hf));
    X.append(point(0.1, 0.01, 0.5*Hb));
    X.append(point(0.2, -0.02, 0.9*Hb));

    for (const scalar t : {0.05, 0.23, 0.8})
    {
        vectorField d, v;
        k->evaluate(X, t, d, v);
        const vectorField vFD(swimTest::fdVelocity(*k, X, t, 1e-5));
        CHECK(swimTest::maxDiff(v, vFD) < 1e-6*max(mag(v)));
    }
}


TEST_CASE("ribbonFin: continuous across the base line, hull held above the blend", "[ribbonFin]")
{
    auto k = swimTest::model(robot);
    const scalar t = 0.09;
    const scalar xi = 0.04;
    const scalar eta = 0.01;
    const scalar theta = thetaExact(xi, t);

    auto x = [&](const scalar zeta)
    {
        return deformed(*k, pointField(1, point(xi, eta, zeta)), t)[0];
    };

    // Value and slope in zeta continuous at zeta = 0 and zeta = Hb (C1)
    const scalar e = 1e-8;
    for (const scalar zeta0 : {0.0, Hb})
    {
        CHECK(mag(x(zeta0 + e) - x(zeta0 - e)) < 3*e);
        const vector below = (x(zeta0) - x(zeta0 - e))/e;
        const vector above = (x(zeta0 + e) - x(zeta0))/e;
        CHECK(mag(above - below) < 1e-6);
    }

    // Half way up the blend zone the angle is w(1/2) = 1/2 of the fin's
    const point mid = x(0.5*Hb);
    const scalar angle =
        std::atan2(mid.z(), mid.y()) - std::atan2(0.5*Hb, eta);
    CHECK(angle == Approx(0.5*theta).margin(1e-12));

    // Below the base line the full angle, above the blend zone nothing
    const point low = x(-0.01);
    CHECK
    (
        std::atan2(low.z(), low.y()) - std::atan2(-0.01, eta)
     == Approx(theta).margin(1e-12)
    );
    const pointField hull({point(xi, eta, Hb), point(0.2, -0.03, 0.05)});
    CHECK(max(mag(k->displacement(hull, t))) == 0);

    // Ahead of and behind the fin: the angle of its nearest end
    const pointField ends
    ({
        point(0, 0, -Hf), point(-0.05, 0, -Hf),
        point(Lf, 0, -Hf), point(Lf + 0.05, 0, -Hf)
    });
    const vectorField d(k->displacement(ends, t));
    CHECK(d[1] == d[0]);
    CHECK(d[3] == d[2]);
}


TEST_CASE("ribbonFin: bad input names the keyword", "[ribbonFin][input]")
{
    const std::string base =
        "type ribbonFin; frequency 1; finLength 0.3; finHeight 0.077;";

    for (const std::string angle : {"0", "95"})
    {
        const std::string msg = swimTest::fatalMessage([&]
        {
            swimTest::model(base + "finWaves 1; thetaMax " + angle + ";");
        });
        CHECK(msg.find("thetaMax") != std::string::npos);
        CHECK(msg.find("(0, 90]") != std::string::npos);
    }

    const std::string msgBoth = swimTest::fatalMessage([&]
    {
        swimTest::model(base + "thetaMax 30; finWaves 1; wavelength 0.3;");
    });
    CHECK(msgBoth.find("wavelength") != std::string::npos);
    CHECK(msgBoth.find("finWaves") != std::string::npos);
    CHECK(msgBoth.find("both") != std::string::npos);

    const std::string msgHeight = swimTest::fatalMessage([]
    {
        swimTest::model
        (
            "type ribbonFin; frequency 1; finLength 0.3; finHeight -0.077;"
            "thetaMax 30; finWaves 1;"
        );
    });
    CHECK(msgHeight.find("finHeight") != std::string::npos);
    CHECK(msgHeight.find("(0, inf)") != std::string::npos);

    const std::string msgBlend = swimTest::fatalMessage([&]
    {
        swimTest::model(base + "thetaMax 30; finWaves 1; hullBlendHeight 0;");
    });
    CHECK(msgBlend.find("hullBlendHeight") != std::string::npos);
}
