/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::swimObservation

Description
    What a swimmer's controller sees at a decision: the body's state and
    the fluid's loads at the end of the last completed time step, and the
    gait inputs then applied.

    yaw is the body's rotation about the kinematics' vertical axis from its
    initial orientation, in (-pi, pi] (0 for bodies that do not rotate).

    A swimmer of a school also sees where every swimmer of the school is
    (school: each one's kinematics origin - its snout - carried by its
    rigid-body motion, all taken at the same time, before any body moves
    on), for a controller that keeps station (stationKeeping).

    The input power and the sensors are the flow's, evaluated only for a
    controller that observes them (swimController::observesFlow: the
    external agent); otherwise the power is NaN and there are no sensors.

SourceFiles
    swimObservation.H

\*---------------------------------------------------------------------------*/

#ifndef swimObservation_H
#define swimObservation_H

#include "vector.H"
#include "point.H"
#include "List.H"
#include "HashTable.H"
#include "word.H"
#include "controlledGait.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

struct swimObservation
{
    //- The flow at one named sensor point
    struct sensor
    {
        word name;

        //- Where the point is now (lab frame) [m]
        point location;

        //- Pressure [Pa] (a kinematic pressure times rhoInf) and velocity
        //  [m/s]
        scalar p;
        vector U;
    };

    //- Time [s]
    scalar time;

    //- Translation of the body from its initial placement [m]
    vector position;

    //- Position and speed along the swimming direction [m], [m/s]
    scalar distance;
    scalar speed;

    //- The swimmer's name (empty for a mesh's one swimmer) and its unit
    //  swimming direction
    word swimmer;
    vector direction;

    //- Where each swimmer of the school is [m] by name, this one included
    //  (empty for a mesh's one swimmer)
    HashTable<point> school;

    //- Yaw angle [rad] and its rate (the angular velocity about the
    //  vertical axis) [rad/s]
    scalar yaw;
    scalar yawRate;

    //- Fluid force [N] and its moment about the global origin [N m]
    vector force;
    vector moment;

    //- Input power P_in = -int t.v_def dS over the body patches [W]
    scalar inputPower;

    //- The sensors, in the order given
    List<sensor> sensors;

    //- The gait inputs applied at this time
    controlledGait::inputs gait;
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
