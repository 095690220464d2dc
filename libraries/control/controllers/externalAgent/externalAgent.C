/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "externalAgent.H"
#include "flatJson.H"
#include "kinematicsInput.H"
#include "addToRunTimeSelectionTable.H"

#include <chrono>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace swimControllers
{
    defineTypeNameAndDebug(externalAgent, 0);
    addToRunTimeSelectionTable(swimController, externalAgent, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

std::vector<double> components(const Foam::vector& v)
{
    return {v.x(), v.y(), v.z()};
}

Foam::flatJson observationMessage
(
    const Foam::swimObservation& obs,
    const Foam::scalar dt
)
{
    Foam::flatJson msg;
    msg.set("time", obs.time);
    msg.set("dt", dt);
    msg.set("position", components(obs.position));
    msg.set("distance", obs.distance);
    msg.set("speed", obs.speed);
    msg.set("yaw", obs.yaw);
    msg.set("yawRate", obs.yawRate);
    msg.set("force", components(obs.force));
    msg.set("moment", components(obs.moment));
    msg.set("frequency", obs.gait.frequency);
    msg.set("amplitude", obs.gait.amplitude);
    msg.set("bias", obs.gait.bias);
    msg.set("wavelength", obs.gait.wavelength);
    if (std::isfinite(obs.inputPower))
    {
        msg.set("inputPower", obs.inputPower);
    }
    for (const Foam::swimObservation::sensor& s : obs.sensors)
    {
        msg.set("x." + s.name, components(s.location));
        msg.set("p." + s.name, s.p);
        msg.set("U." + s.name, components(s.U));
    }
    return msg;
}

}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::swimControllers::externalAgent::externalAgent
(
    const checkedDict& dict,
    const controlledGait& gait,
    const Time&
)
:
    swimController(dict),
    gait_(gait),
    address_(dict.get<string>("address")),
    channel_(),
    reference_(std::nan("")),
    linkSeconds_(0),
    fastestLinkSeconds_(GREAT),
    decisions_(0)
{
    const scalar timeout =
        kinematicsInput::readOrDefault
        (
            dict, "timeout", 60, kinematicsInput::positive()
        );
    if (Pstream::master())
    {
        channel_.reset(new agentChannel(address_, timeout));
    }
    Info<< "externalAgent: the agent at " << address_.c_str()
        << " decides the gait" << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::swimControllers::externalAgent::~externalAgent()
{
    if (decisions_)
    {
        Info<< "externalAgent: " << decisions_ << " decisions, "
            << 1e3*linkSeconds_/decisions_ << " ms per decision in the link"
            << " to the agent (shortest " << 1e3*fastestLinkSeconds_
            << " ms)" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::controlledGait::inputs Foam::swimControllers::externalAgent::update
(
    const swimObservation& obs,
    const scalar dt
)
{
    const std::string observation = observationMessage(obs, dt).str();

    // The master asks the agent; its reply, or its error, on every rank
    string reply, errorName, error;
    const auto start = std::chrono::steady_clock::now();
    if (channel_)
    {
        try
        {
            reply = channel_->request(observation);
        }
        catch (const agentChannel::timeout& err)
        {
            errorName = "agentTimeout";
            error =
                "the agent at " + address_ + " sent no action ("
              + err.what() + "): it died, is stuck or never started."
                " Last observation: " + observation;
        }
    }
    const double seconds =
        std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start
        ).count();
    Pstream::scatter(reply);
    Pstream::scatter(errorName);
    Pstream::scatter(error);
    if (!errorName.empty())
    {
        throw decisionError(errorName, error);
    }

    linkSeconds_ += seconds;
    fastestLinkSeconds_ = min(fastestLinkSeconds_, seconds);
    ++decisions_;

    controlledGait::inputs target = gait_.target();
    try
    {
        const flatJson action = flatJson::parse(reply);
        for (const std::string& key : action.keys())
        {
            const double x = action.scalar(key);
            if (key == "frequency")
            {
                target.frequency = x;
            }
            else if (key == "amplitude")
            {
                target.amplitude = x;
            }
            else if (key == "bias")
            {
                target.bias = x;
            }
            else if (key == "wavelength")
            {
                target.wavelength = x;
            }
            else if (key == "reference")
            {
                reference_ = x;
            }
            else
            {
                throw flatJson::parseError
                (
                    "unknown key '" + key + "' (valid: frequency, amplitude,"
                    " bias, wavelength, reference)"
                );
            }
        }
        if
        (
            !(target.frequency > 0) || !(target.amplitude >= 0)
         || !(target.wavelength > 0)
        )
        {
            throw flatJson::parseError
            (
                "frequency and wavelength must be > 0 and amplitude >= 0"
            );
        }
        if (target.wavelength != 1 && !gait_.wavelengthControllable())
        {
            throw flatJson::parseError
            (
                "the kinematics model has no body wave whose wavelength can"
                " change: leave wavelength at 1"
            );
        }
    }
    catch (const flatJson::parseError& err)
    {
        throw decisionError
        (
            "agentMalformedAction",
            "the action of the agent at " + address_ + " is not valid: "
          + err.what() + ". Expected a flat JSON object such as"
            " {\"frequency\": 1.2} (doc/control.md#messages)"
        );
    }
    return target;
}


// ************************************************************************* //
