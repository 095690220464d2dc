/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "controlHistory.H"
#include "Time.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::controlHistory::open()
{
    // In the folder of the start time, beside body.dat; a run from the same
    // start time replaces the file
    const fileName dir
    (
        baseFileDir()/prefix_/Time::timeName(fileObr_.time().startTime().value())
    );
    mkDir(dir);
    filePtr_.reset(new OFstream(dir/(fileName_ + ".dat")));
    initStream(*filePtr_);
    OFstream& os = *filePtr_;

    writeHeader(os, "swimmerMotion controller decisions");
    writeCommented(os, "time [s]");
    writeTabbed(os, referenceName_);
    for
    (
        const char* column :
        {
            "speed [m/s]", "yaw [rad]", "yawRate [rad/s]", "frequency [Hz]",
            "amplitude",
            "bias", "wavelength", "targetFrequency [Hz]", "targetAmplitude",
            "targetBias", "targetWavelength"
        }
    )
    {
        writeTabbed(os, column);
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::controlHistory::controlHistory
(
    const objectRegistry& mesh,
    const word& referenceName,
    const fileName& folder
)
:
    functionObjects::writeFile(mesh, folder, "control"),
    referenceName_(referenceName)
{
    writePrecision_ = 12;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::controlHistory::write
(
    const swimObservation& obs,
    const scalar reference,
    const controlledGait::inputs& target
)
{
    if (!Pstream::master())
    {
        return;
    }
    if (!filePtr_)
    {
        open();
    }

    OFstream& os = file();
    const int w = charWidth();
    os  << setw(w) << obs.time
        << tab << setw(w) << reference
        << tab << setw(w) << obs.speed
        << tab << setw(w) << obs.yaw
        << tab << setw(w) << obs.yawRate
        << tab << setw(w) << obs.gait.frequency
        << tab << setw(w) << obs.gait.amplitude
        << tab << setw(w) << obs.gait.bias
        << tab << setw(w) << obs.gait.wavelength
        << tab << setw(w) << target.frequency
        << tab << setw(w) << target.amplitude
        << tab << setw(w) << target.bias
        << tab << setw(w) << target.wavelength
        << endl;
}


// ************************************************************************* //
