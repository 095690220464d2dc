/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    swimFoam's controllers: piLoop on a first-order plant against the closed
    form of the continuous loop, anti-windup, speedPI and headingPI
    selected from dictionaries, headingPI's yaw-rate term against the
    critically damped closed form, a restart in the middle of a manoeuvre
    (gait and controller state round trip) continuing exactly, flatJson.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "piLoop.H"
#include "swimController.H"
#include "headingPI.H"
#include "flatJson.H"
#include "swimControlLoop.H"
#include "mathematicalConstants.H"
#include <cmath>

using namespace Foam;

namespace
{

//- The plant y' = -a y + b u over dt with u held (exact)
scalar plantStep(const scalar y, const scalar u, const scalar dt)
{
    const scalar a = 1, b = 1;
    const scalar E = std::exp(-a*dt);
    return y*E + b*u/a*(1 - E);
}

const std::string mackerel =
    "type travellingWave; length 0.3; wavelength 0.285; frequency 2;"
    "envelope polynomial ((0.02 0) (-0.08 1) (0.16 2));";

//- The controller of dictionary text for the gait of k
autoPtr<swimController> controller
(
    swimmerKinematics& k,
    const std::string& text
)
{
    return swimController::New
    (
        swimTest::dict(text), k.gait(), swimTest::runTime()
    );
}

}


TEST_CASE("piLoop: first-order plant against the closed form", "[control]")
{
    // y' = -y + u, u = kp e + ki int e, e = 1 - y: Y/R = (s + 2)/(s^2 + 2s + 2)
    // for kp = 1, ki = 2; the step response y = 1 - exp(-t) cos t
    piLoop pi(1, 2, -100, 100, 0);
    const scalar dt = 1e-4;
    scalar y = 0, worst = 0;
    for (label n = 0; n < 100000; ++n)
    {
        const scalar u = pi.update(1 - y, dt);
        y = plantStep(y, u, dt);
        const scalar t = (n + 1)*dt;
        worst = max(worst, std::abs(y - (1 - std::exp(-t)*std::cos(t))));
    }
    INFO("largest |y - y_exact| over 10 s: " << worst);
    CHECK(worst < 2e-4);
    CHECK(std::abs(y - 1) < 1e-4);
}


TEST_CASE("piLoop: anti-windup", "[control]")
{
    // The output saturates at 1.2 from the start; the integral must not
    // grow while it does, so the plant reaches 1 without overshoot (with a
    // winding integral: 17 % overshoot)
    piLoop pi(5, 5, 0, 1.2, 0);
    const scalar dt = 1e-3;
    scalar y = 0, yMax = 0;
    bool saturatedWithIntegral = false;
    for (label n = 0; n < 15000; ++n)
    {
        const scalar e = 1 - y;
        const scalar u = pi.update(e, dt);
        if (5*e > 1.2 && pi.integral() != 0)
        {
            saturatedWithIntegral = true;
        }
        y = plantStep(y, u, dt);
        yMax = max(yMax, y);
    }
    INFO("largest y " << yMax);
    CHECK_FALSE(saturatedWithIntegral);
    CHECK(yMax < 1.001);
    CHECK(std::abs(y - 1) < 1e-5);
}


TEST_CASE("piLoop: bad limits", "[control]")
{
    const std::string msg = swimTest::fatalMessage([]
    {
        piLoop(swimTest::dict("kp 1; ki 1; min 2; max 1;"), 1.5);
    });
    CHECK(msg.find("'min'") != std::string::npos);
    CHECK(msg.find("min < max") != std::string::npos);

    const std::string sign = swimTest::fatalMessage([]
    {
        piLoop(swimTest::dict("kp -1; ki 1; min -1; max 1;"), 0);
    });
    CHECK(sign.find("same sign") != std::string::npos);
}


TEST_CASE("speedPI: frequency up when too slow, down when too fast", "[control]")
{
    autoPtr<swimmerKinematics> k(swimTest::model(mackerel));
    autoPtr<swimController> c
    (
        controller
        (
            *k,
            "type speedPI; input frequency; speed constant 0.3;"
            "kp 2; ki 1; min 0.5; max 4;"
        )
    );
    swimObservation obs{};
    obs.time = 0;
    obs.speed = 0.1;
    // kp e = 2*0.2 = 0.4 Hz above f0 = 2
    CHECK(std::abs(c->update(obs, 0).frequency - 2.4) < 1e-14);
    obs.speed = 0.5;
    CHECK(c->update(obs, 0).frequency < 2);
    CHECK(c->reference(0) == 0.3);
}


TEST_CASE("speedPI: on the wavelength", "[control]")
{
    const std::string wavelengthPI =
        "type speedPI; input wavelength; speed constant 0.3;"
        "kp 2; ki 1; min 0.5; max 1.5;";
    autoPtr<swimmerKinematics> k(swimTest::model(mackerel));
    autoPtr<swimController> c(controller(*k, wavelengthPI));
    swimObservation obs{};
    obs.speed = 0.2;
    // W = 1 + kp e = 1 + 2*0.1; the frequency and the amplitude stay
    const controlledGait::inputs u = c->update(obs, 0);
    CHECK(std::abs(u.wavelength - 1.2) < 1e-14);
    CHECK(u.frequency == 2);
    CHECK(u.amplitude == 1);

    // a model without a body wave has no wavelength to control
    const std::string ray =
        "type cownoseRay; frequency 1.04; chordLength 0.5; span 0.35;"
        "chordWaves 0.4; thetaMax 65; rootOffset 0.05;";
    autoPtr<swimmerKinematics> r(swimTest::model(ray));
    const std::string msg =
        swimTest::fatalMessage([&]{ controller(*r, wavelengthPI); });
    CHECK(msg.find("Keyword 'input'") != std::string::npos);
    CHECK(msg.find("no body wave") != std::string::npos);
}


TEST_CASE("headingPI: wrapped yaw error", "[control]")
{
    using constant::mathematical::pi;
    CHECK(std::abs(swimControllers::headingPI::wrap(1.5*pi) + 0.5*pi) < 1e-15);
    CHECK(std::abs(swimControllers::headingPI::wrap(-1.5*pi) - 0.5*pi) < 1e-15);
    CHECK(swimControllers::headingPI::wrap(pi) == pi);

    autoPtr<swimmerKinematics> k(swimTest::model(mackerel));
    autoPtr<swimController> c
    (
        controller
        (
            *k,
            "type headingPI; yaw constant 170; kp 0.5; ki 0; min -1; max 1;"
        )
    );
    swimObservation obs{};
    // at -170 deg the short way to 170 deg is -20 deg
    obs.yaw = -170*pi/180;
    CHECK(std::abs(c->update(obs, 0).bias + 0.5*20*pi/180) < 1e-12);
}


TEST_CASE("headingPI: yaw-rate feedback on a damped integrator", "[control]")
{
    // The yaw's period-mean response to the bias, psi'' + a psi' = K b
    // (the form measured on the cownose ray), with b = kp e - kd psi' and
    // ki = 0: psi'' + (a + K kd) psi' + K kp psi = K kp psi*, critically
    // damped for (a + K kd)^2 = 4 K kp: psi = psi*(1 - (1 + w t) e^(-w t)),
    // w = sqrt(K kp)
    const scalar a = 1.3, K = 9, kp = 0.16, w = std::sqrt(K*kp);
    const scalar kd = (2*w - a)/K;
    autoPtr<swimmerKinematics> k(swimTest::model(mackerel));
    autoPtr<swimController> c
    (
        controller
        (
            *k,
            "type headingPI; yaw constant 20; kp " + std::to_string(kp)
          + "; ki 0; kd " + std::to_string(kd) + "; min -1; max 1;"
        )
    );
    const scalar target = 20*constant::mathematical::pi/180;
    const scalar dt = 1e-4;

    // 10 s of the plant under a controller: the largest difference from
    // the closed form and the largest overshoot
    auto respond = [&](swimController& ctrl)
    {
        swimObservation obs{};
        scalar psi = 0, r = 0, worst = 0, overshoot = 0;
        for (label n = 0; n < 100000; ++n)
        {
            obs.time = n*dt;
            obs.yaw = psi;
            obs.yawRate = r;
            const scalar b = ctrl.update(obs, dt).bias;
            // semi-implicit Euler of the plant over dt with b held
            r = (r + dt*K*b)/(1 + a*dt);
            psi += dt*r;
            const scalar t = (n + 1)*dt;
            const scalar exact = target*(1 - (1 + w*t)*std::exp(-w*t));
            worst = max(worst, std::abs(psi - exact));
            overshoot = max(overshoot, psi - target);
        }
        return std::make_pair(worst, overshoot);
    };

    const auto [worst, overshoot] = respond(*c);
    INFO("largest |psi - closed form| " << worst << " rad");
    CHECK(worst < 1e-3*target);
    CHECK(overshoot < 1e-3*target);

    // Without the rate term the same kp overshoots (zeta = a/(2 w) = 0.54)
    autoPtr<swimController> pOnly
    (
        controller
        (
            *k,
            "type headingPI; yaw constant 20; kp " + std::to_string(kp)
          + "; ki 0; min -1; max 1;"
        )
    );
    CHECK(respond(*pOnly).second > 0.1*target);

    // kd of the wrong sign is a named error
    CHECK
    (
        swimTest::fatalMessage
        (
            [&]
            {
                controller
                (
                    *k,
                    "type headingPI; yaw constant 20; kp 0.2; ki 0; kd -0.1;"
                    "min -1; max 1;"
                );
            }
        ).find("Keyword 'kd' -0.1") != std::string::npos
    );
}


TEST_CASE("speedPI: restart in the middle of a manoeuvre", "[control]")
{
    // A toy swimmer U' = 0.5 (0.15 f A - U) with speedPI on the frequency:
    // the run stopped at step 40 (in a blend) and continued from the
    // written gait and controller state gives the uninterrupted run
    const std::string speedPI =
        "type speedPI; input frequency; speed table ((0 0.4) (0.2 0.6));"
        "kp 3; ki 4; min 0.5; max 5;";
    const pointField X(1, point(0.3, 0, 0));
    const scalar dt = 0.005;

    struct swimmer
    {
        autoPtr<swimmerKinematics> k;
        autoPtr<swimController> c;
        scalar U;
    };
    auto make = [&]()
    {
        swimmer s;
        s.k = swimTest::model(mackerel);
        s.c = controller(*s.k, speedPI);
        s.U = 0;
        return s;
    };
    auto step = [&](swimmer& s, const label n)
    {
        const scalar t = n*dt;
        swimObservation obs{};
        obs.time = t;
        obs.speed = s.U;
        obs.gait = s.k->gait().values(t);
        s.k->gait().setTarget(t, s.c->update(obs, n ? dt : 0));
        const controlledGait::inputs g = s.k->gait().values(t + dt);
        s.U += dt*0.5*(0.15*g.frequency*g.amplitude - s.U);
    };

    swimmer a = make();
    for (label n = 0; n < 40; ++n)
    {
        step(a, n);
    }

    OStringStream os;
    a.k->gait().writeState(os);
    os.beginBlock("controller");
    a.c->writeState(os);
    os.endBlock();
    const dictionary state(swimTest::dict(os.str()));

    swimmer b = make();
    b.k->gait().readState(state);
    b.c->readState(state.subDict("controller"));
    b.U = a.U;

    for (label n = 40; n < 120; ++n)
    {
        step(a, n);
        step(b, n);
    }
    CHECK(a.U == b.U);
    CHECK(a.k->gait().values(0.6).frequency > 2);
    vectorField da, va, db, vb;
    a.k->evaluate(X, 0.6, da, va);
    b.k->evaluate(X, 0.6, db, vb);
    CHECK(swimTest::maxDiff(da, db) == 0);
    CHECK(swimTest::maxDiff(va, vb) == 0);
}


TEST_CASE("swimControlLoop: decisions every interval", "[control]")
{
    // Steps of 0.005 s, decisions every 0.02 s: at 0, 0.02, 0.04, ...;
    // between them the gait's target stays
    autoPtr<swimmerKinematics> k(swimTest::model(mackerel));
    const dictionary dict(swimTest::dict
    (
        "controller { type speedPI; speed constant 0.3; kp 1; ki 0;"
        "min 0.5; max 4; interval 0.02; }"
    ));
    // A fresh start: the shared time database at time 0 (other tests move
    // it), else the loop would look for a restart record
    Time& runTime = swimTest::runTime();
    const scalar t0 = runTime.value();
    const label i0 = runTime.timeIndex();
    runTime.setTime(0, 0);
    swimControlLoop loop(runTime, dict, k->gait());
    runTime.setTime(t0, i0);
    label decisions = 0;
    scalar lastTarget = -1;
    for (label n = 0; n <= 20; ++n)
    {
        swimObservation obs{};
        obs.time = n*0.005;
        obs.speed = 0.01*n;
        loop.update(obs);
        const scalar target = k->gait().target().frequency;
        if (target != lastTarget)
        {
            ++decisions;
            INFO("decision at step " << n);
            CHECK(n % 4 == 0);
            // kp e above f0 = 2 with the speed seen then
            CHECK(std::abs(target - (2 + (0.3 - 0.01*n))) < 1e-14);
        }
        lastTarget = target;
    }
    CHECK(decisions == 6);
}


TEST_CASE("flatJson: round trip and malformed messages", "[control]")
{
    flatJson m;
    m.set("time", 0.1);
    m.set("position", std::vector<double>{1.0/3, -2e-300, 0});
    const flatJson r = flatJson::parse(m.str());
    CHECK(r.scalar("time") == 0.1);
    CHECK(r.array("position")[0] == 1.0/3);
    CHECK(r.array("position")[1] == -2e-300);

    const flatJson a = flatJson::parse(" {\"frequency\": 1.25e0 , \"x\": true} ");
    CHECK(a.scalar("frequency") == 1.25);
    CHECK(a.scalar("x") == 1);
    CHECK(flatJson::parse("{}").keys().empty());

    for
    (
        const char* bad :
        {
            "", "{", "{\"f\": }", "{\"f\": \"1\"}", "{\"f\": 1} x",
            "{\"f\": {\"g\": 1}}", "{\"f\": nan}", "{\"f\": 1, \"f\": 2}",
            "[1]"
        }
    )
    {
        INFO(bad);
        CHECK_THROWS_AS(flatJson::parse(bad), flatJson::parseError);
    }
}


// ************************************************************************* //
