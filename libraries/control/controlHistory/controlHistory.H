/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::controlHistory

Description
    The decisions of a swimmer's controller, one row per decision, written
    by the master through OpenFOAM's functionObjects::writeFile to

        postProcessing/swimmerMotion/<startTime>/control.dat

    with the columns (units in brackets)

        time [s]  <reference>  speed [m/s]  yaw [rad]  yawRate [rad/s]
        frequency [Hz]  amplitude  bias  wavelength  targetFrequency [Hz]
        targetAmplitude  targetBias  targetWavelength

    the reference being what the controller holds the swimmer to (its
    target speed, yaw, ...), the gait inputs those applied at the decision
    and the targets those it set. Rows are flushed as written.

SourceFiles
    controlHistory.C

\*---------------------------------------------------------------------------*/

#ifndef controlHistory_H
#define controlHistory_H

#include "writeFile.H"
#include "swimObservation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class controlHistory
:
    public functionObjects::writeFile
{
    // Private data

        //- Name of the reference column
        const word referenceName_;


    // Private Member Functions

        //- Open the file of this start time and write the header
        void open();


public:

    // Constructors

        //- The decisions in postProcessing/<folder>/<startTime>
        controlHistory
        (
            const objectRegistry& mesh,
            const word& referenceName,
            const fileName& folder = "swimmerMotion"
        );


    // Member Functions

        //- Append the row of one decision
        void write
        (
            const swimObservation& obs,
            const scalar reference,
            const controlledGait::inputs& target
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
