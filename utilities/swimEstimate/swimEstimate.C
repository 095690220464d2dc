/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Application
    swimEstimate

Group
    grpSwimFoamUtilities

Description
    Reduced-order estimates of a swimmer's performance before (or beside) a
    CFD run. Reads a dictionary with up to four sections, each computed if
    its sub-dictionary is present, prints a table per section and writes
    CSV files (full precision) in the output directory:

      - elongatedBody: Lighthill's elongated-body efficiencies eta_EBT and
        eta_EBT2 over the slip U/V (class elongatedBodyEstimate);
        elongatedBody.csv "slip,etaEBT,etaEBT2".
      - ribbonFin: the ribbon-fin thrust law, the steady free-swimming slip,
        speed and Strouhal number, and the efficiency curve
        eta = T U/(T U + P_lat,rms) of the ribbon-fin robot study's
        lateral-power model with its peak (class ribbonFinEstimate);
        ribbonFin.csv "slip,speed,thrust,usefulPower,totalPower,efficiency"
        and ribbonFinSummary.csv.
      - swimmingNumber: speed and Reynolds number from the swimming-number
        scaling, turbulence inlet values and the first-cell height for a
        target y+ (class swimmingNumberEstimate); swimmingNumber.csv.
      - surgeTransient: the start-up M (1 + Ax) dU/dt = T(U) - D(U) by
        CVODE, acceleration times and approach to the steady speed (class
        surgeTransient); surgeTransient.csv "time,speed,distance,
        acceleration,thrust,drag" and surgeTransientSummary.csv.

    The summary files have the header "quantity,value,unit"; an
    acceleration time not reached by endTime is written as -1.
    The estimates need no mesh and no system/controlDict.

Usage
    \b swimEstimate [OPTION]

    Options:
      - \par -dict \<file\>
        Read this file instead of system/swimEstimateDict

      - \par -outputDir \<dir\>
        Output directory, relative to the case unless absolute
        (default postProcessing/swimEstimate)

    The dictionary (the keywords of each section are those of its class):
    \verbatim
    elongatedBody
    {
        length      0.3;
        wavelength  0.285;
        envelope    polynomial ((0.02 0) (-0.08 1) (0.16 2));
        slip        (0.5 0.6 0.7 0.8 0.9 1);
    }
    ribbonFin
    {
        rho 1000; finLength 0.30; finHeight 0.077; thetaMax 30;
        frequency 1; finWaves 2; Cx 0.5; Cy 0.5; addedMassCoefficient 1;
        hullFrontalArea 0.00796; hullDragCoefficient 0.76;
    }
    swimmingNumber
    {
        length 0.3; nu 1e-6; frequency 2; amplitude 0.03;
    }
    surgeTransient
    {
        mass                 3.26;
        addedMassCoefficient 0.2;
        thrust      { type ribbonFin; } // the ribbonFin section's T(U); or
        // thrust   { type constant; value 0.05; }  // T [N] > 0
        rho                  1000;      // drag: D = 1/2 rho CD A U|U|;
        dragCoefficient      0.4;       // with the ribbonFin thrust, these
        frontalArea          0.00796;   // default to its rho and hull
        endTime              20;
        writeInterval        0.05;
        tolerances           (0.05 0.01);
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "OFstream.H"
#include "kinematicsInput.H"
#include "elongatedBodyEstimate.H"
#include "ribbonFinEstimate.H"
#include "swimmingNumberEstimate.H"
#include "surgeTransient.H"

#include <cstdio>
#include <limits>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Output helpers

//- A number in a column of the given width, 6 significant digits
std::string column(const scalar x, const int width = 13)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%*.6g", width, x);
    return buf;
}


void printHeading(const std::string& title)
{
    Info<< nl << title.c_str() << nl
        << std::string(title.size(), '=').c_str() << nl;
}


//- "  name : value unit", aligned
void printQuantity
(
    const std::string& name,
    const scalar value,
    const std::string& unit = ""
)
{
    char buf[160];
    std::snprintf
    (
        buf, sizeof(buf), "  %-34s %13.6g %s", name.c_str(), value, unit.c_str()
    );
    Info<< buf << nl;
}


void printRow(std::initializer_list<scalar> values)
{
    std::string row;
    for (const scalar x : values)
    {
        row += column(x);
    }
    Info<< row.c_str() << nl;
}


void printColumnNames(std::initializer_list<const char*> names)
{
    std::string row;
    for (const char* name : names)
    {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%13s", name);
        row += buf;
    }
    Info<< row.c_str() << nl;
}


//- Every stride-th row keeps a printed table at about 20 rows
label printStride(const label nRows)
{
    return max(label(1), label(std::lround(nRows/20.0)));
}


//- A CSV file in full precision
class csvFile
{
    OFstream os_;

public:

    csvFile(const fileName& file, const std::string& header)
    :
        os_(file)
    {
        os_.precision(std::numeric_limits<scalar>::max_digits10);
        os_ << header.c_str() << nl;
    }

    void row(std::initializer_list<scalar> values)
    {
        bool first = true;
        for (const scalar x : values)
        {
            os_ << (first ? "" : ",") << x;
            first = false;
        }
        os_ << nl;
    }

    void quantity(const word& name, const scalar value, const word& unit)
    {
        os_ << name << ',' << value << ',' << unit << nl;
    }

    const fileName& name() const
    {
        return os_.name();
    }
};


// Input

dictionary readEstimateDict(const argList& args)
{
    fileName file
    (
        args.found("dict")
      ? args.get<fileName>("dict")
      : args.path()/"system"/"swimEstimateDict"
    );
    file.expand();
    if (!isFile(file))
    {
        FatalErrorInFunction
            << "Cannot find the estimate dictionary " << file
            << " (use -dict for another file)" << exit(FatalError);
    }
    IFstream is(file);
    return dictionary(is);
}


fileName outputDirectory(const argList& args)
{
    fileName dir
    (
        args.getOrDefault<fileName>("outputDir", "postProcessing/swimEstimate")
    );
    dir.expand();
    return dir.isAbsolute() ? dir : args.path()/dir;
}


// Sections

void elongatedBodySection(const dictionary& dict, const fileName& outputDir)
{
    const elongatedBodyEstimate ebt(dict);

    printHeading("elongatedBody: elongated-body theory (Lighthill)");
    Info<< "  eta_EBT  = (1 + beta)/2,  beta = U/V" << nl
        << "  eta_EBT2 = eta_EBT - alpha^2 beta^2/(2 (1 + beta)),"
        << "  alpha = (lambda/(2 pi)) h'(L)/h(L)" << nl;
    printQuantity("tail amplitude h(L)", ebt.tailAmplitude(), "m");
    printQuantity("h'(L)/h(L)", ebt.tailLogSlope(), "1/m");
    printQuantity("alpha", ebt.alpha());

    csvFile csv(outputDir/"elongatedBody.csv", "slip,etaEBT,etaEBT2");
    printColumnNames({"U/V", "eta_EBT", "eta_EBT2"});
    for (const scalar beta : ebt.slip())
    {
        const scalar eta = ebt.efficiency(beta);
        const scalar eta2 = ebt.correctedEfficiency(beta);
        printRow({beta, eta, eta2});
        csv.row({beta, eta, eta2});
    }
    Info<< "Wrote " << csv.name() << nl;
}


void printRibbonFinModel(const ribbonFinEstimate& fin)
{
    Info<< "  Convention: xi from the fin's anterior to its posterior end;"
        << " the wave runs to +xi" << nl
        << "  at V = f lambda, the swimmer to -xi at U > 0 (water arrives"
        << " at +U); thrust > 0 forwards;" << nl
        << "  powers > 0 when the fin works on the water. beta = U/V." << nl
        << "  Thrust  T = 1/2 Cx rho Ae (V - U)|V - U|,"
        << "  Ae = 2 Lf Hf sin(thetaMax)" << nl
        << "  Steady  1/2 rho CD Ap U^2 = T:"
        << "  U/V = 1/(1 + sqrt(Ap CD/(Ae Cx)))" << nl
        << "  St = f A_pp/U, A_pp = 2 Hf sin(thetaMax) (peak-to-peak"
        << " excursion of the fin edge)" << nl
        << "  Lateral power on " << fin.rays() << " rays x "
        << fin.rayElements() << " elements (strips Lf/" << fin.rays()
        << " wide centred at xi_i = (i - 1/2) Lf/" << fin.rays() << "," << nl
        << "  elements centred at z_j = (j - 1/2) Hf/" << fin.rayElements()
        << "), RMS over " << fin.samplesPerPeriod()
        << " samples per period:" << nl
        << "    v = z theta_t, a = z theta_tt along the element's path"
        << nl
        << "    F = 1/2 Cy rho v|v| dx dz + Ca (pi/4) rho dx dz^2 a,"
        << "  P_lat = sum F v,  P_lat,rms = sqrt(<P_lat^2>)" << nl
        << "  eta = T U/(T U + P_lat,rms) (peak at U/V = 1/3)" << nl;
}


//- The ribbon fin, if present (the surge transient may use its thrust)
autoPtr<ribbonFinEstimate> ribbonFinSection
(
    const dictionary& dict,
    const fileName& outputDir
)
{
    autoPtr<ribbonFinEstimate> finPtr(new ribbonFinEstimate(dict));
    const ribbonFinEstimate& fin = *finPtr;

    printHeading("ribbonFin: thrust law, free swimming, lateral-power efficiency");
    printRibbonFinModel(fin);

    const scalar Us = fin.steadySpeed();
    const ribbonFinEstimate::curvePoint steady = fin.evaluate(fin.steadySlip());
    const ribbonFinEstimate::curvePoint peak = fin.peakEfficiency();

    printQuantity("wave speed V", fin.waveSpeed(), "m/s");
    printQuantity("swept area Ae", fin.sweptArea(), "m^2");
    printQuantity("fin-edge excursion A_pp", fin.peakToPeak(), "m");
    printQuantity("tethered thrust T(0)", fin.thrust(0), "N");
    printQuantity("steady slip U/V", fin.steadySlip());
    printQuantity("steady speed U", Us, "m/s");
    printQuantity("steady thrust = hull drag", fin.thrust(Us), "N");
    printQuantity("Strouhal St at steady U", fin.strouhal(Us));
    printQuantity("lateral power P_lat,rms", fin.lateralPower(), "W");
    printQuantity("  its drag term alone (RMS)", fin.dragPower(), "W");
    printQuantity("  its added mass alone (RMS)", fin.addedMassPower(), "W");
    printQuantity("efficiency at steady U", steady.efficiency);
    printQuantity("peak efficiency at U/V", peak.slip);
    printQuantity("peak efficiency eta_max", peak.efficiency);

    csvFile csv
    (
        outputDir/"ribbonFin.csv",
        "slip,speed,thrust,usefulPower,totalPower,efficiency"
    );
    const List<ribbonFinEstimate::curvePoint> curve(fin.efficiencyCurve());
    const label stride = printStride(curve.size());
    Info<< "  Efficiency curve (one point in " << stride << "; all in the"
        << " CSV file):" << nl;
    printColumnNames({"U/V", "U [m/s]", "T [N]", "TU [W]", "P_tot [W]",
        "eta"});
    forAll(curve, k)
    {
        const ribbonFinEstimate::curvePoint& p = curve[k];
        const std::initializer_list<scalar> values
        {
            p.slip, p.speed, p.thrust, p.usefulPower, p.totalPower,
            p.efficiency
        };
        csv.row(values);
        if ((k + 1) % stride == 0)
        {
            printRow(values);
        }
    }

    csvFile summary(outputDir/"ribbonFinSummary.csv", "quantity,value,unit");
    summary.quantity("waveSpeed", fin.waveSpeed(), "m/s");
    summary.quantity("sweptArea", fin.sweptArea(), "m^2");
    summary.quantity("peakToPeak", fin.peakToPeak(), "m");
    summary.quantity("tetheredThrust", fin.thrust(0), "N");
    summary.quantity("steadySlip", fin.steadySlip(), "-");
    summary.quantity("steadySpeed", Us, "m/s");
    summary.quantity("steadyThrust", fin.thrust(Us), "N");
    summary.quantity("steadyStrouhal", fin.strouhal(Us), "-");
    summary.quantity("lateralPower", fin.lateralPower(), "W");
    summary.quantity("lateralDragPower", fin.dragPower(), "W");
    summary.quantity("lateralAddedMassPower", fin.addedMassPower(), "W");
    summary.quantity("steadyEfficiency", steady.efficiency, "-");
    summary.quantity("peakSlip", peak.slip, "-");
    summary.quantity("peakEfficiency", peak.efficiency, "-");
    Info<< "Wrote " << csv.name() << " and " << summary.name() << nl;

    return finPtr;
}


void swimmingNumberSection(const dictionary& dict, const fileName& outputDir)
{
    const swimmingNumberEstimate sw(dict);
    const word regime(sw.laminar() ? "laminar" : "turbulent");

    printHeading("swimmingNumber: speed from Re ~ Sw^a (Gazzola et al. 2014)");
    Info<< "  Sw = 2 pi f A L/nu; Re = " << sw.laminarPrefactor()
        << " Sw^(4/3) while < " << sw.transitionRe() << ", else Re = "
        << sw.turbulentPrefactor() << " Sw" << nl
        << "  k = 3/2 (I U)^2, omega = sqrt(k)/(Cmu^(1/4) l),"
        << " epsilon = Cmu^(3/4) k^(3/2)/l" << nl
        << "  Cf at Re_x = Re: "
        << (sw.laminar() ? "0.664 Re_x^(-1/2) (Blasius)" : "0.026 Re_x^(-1/7)")
        << "; y = y+ nu/u_tau, u_tau = U sqrt(Cf/2)" << nl
        << "  regime: " << regime << nl;

    csvFile csv(outputDir/"swimmingNumber.csv", "quantity,value,unit");
    auto report = [&csv](const word& name, const std::string& label,
        const scalar value, const word& unit)
    {
        printQuantity(label, value, unit);
        csv.quantity(name, value, unit);
    };
    report("swimmingNumber", "swimming number Sw", sw.swimmingNumber(), "-");
    report("reynolds", "Reynolds number Re", sw.reynolds(), "-");
    report("laminar", "laminar (1) or turbulent (0)", sw.laminar(), "-");
    report("speed", "speed U", sw.speed(), "m/s");
    report("strouhal", "Strouhal St = f 2A/U", sw.strouhal(), "-");
    report("turbulentIntensity", "turbulence intensity I", sw.intensity(), "-");
    report("mixingLength", "turbulence length scale l", sw.mixingLength(), "m");
    report("k", "k", sw.k(), "m^2/s^2");
    report("omega", "omega", sw.omega(), "1/s");
    report("epsilon", "epsilon", sw.epsilon(), "m^2/s^3");
    report("viscosityRatio", "nut/nu", sw.viscosityRatio(), "-");
    report("skinFriction", "skin friction Cf", sw.skinFriction(), "-");
    report("frictionVelocity", "friction velocity u_tau",
        sw.frictionVelocity(), "m/s");
    report("yPlus", "target y+", sw.yPlus(), "-");
    report("firstCellCentre", "first cell centre y", sw.firstCellCentre(), "m");
    report("firstCellHeight", "first cell height 2y",
        2*sw.firstCellCentre(), "m");
    Info<< "Wrote " << csv.name() << nl;
}


// Surge transient

//- The thrust law of thrust { type constant | ribbonFin; }, and the fin
//  whose law it is (null for a constant thrust)
struct thrustChoice
{
    surgeTransient::forceLaw law;
    const ribbonFinEstimate* fin;
};


thrustChoice readThrust
(
    const dictionary& surgeDict,
    const ribbonFinEstimate* fin
)
{
    const dictionary& dict = surgeDict.subDict("thrust");
    const word type(dict.get<word>("type"));

    if (type == "constant")
    {
        const scalar T =
            kinematicsInput::read(dict, "value", kinematicsInput::positive());
        return {[T](const scalar) { return T; }, nullptr};
    }
    if (type == "ribbonFin")
    {
        if (!fin)
        {
            FatalIOErrorInFunction(dict)
                << "'type ribbonFin' in dictionary " << dict.name()
                << " needs the ribbonFin section" << exit(FatalIOError);
        }
        return {[fin](const scalar U) { return fin->thrust(U); }, fin};
    }

    FatalIOErrorInFunction(dict)
        << "Keyword 'type' in dictionary " << dict.name() << " is '" << type
        << "'; valid: (constant ribbonFin)" << exit(FatalIOError);
    return {};
}


//- A drag input of the surge section; with the ribbonFin thrust it
//  defaults to the fin section's value
scalar readDragInput
(
    const dictionary& dict,
    const word& key,
    const ribbonFinEstimate* fin,
    const scalar finValue
)
{
    return
        fin
      ? kinematicsInput::readOrDefault
        (
            dict, key, finValue, kinematicsInput::positive()
        )
      : kinematicsInput::read(dict, key, kinematicsInput::positive());
}


void surgeTransientSection
(
    const dictionary& dict,
    const ribbonFinEstimate* fin,
    const fileName& outputDir
)
{
    const thrustChoice thrust = readThrust(dict, fin);
    const ribbonFinEstimate* finThrust = thrust.fin;

    const scalar rho = readDragInput
    (
        dict, "rho", finThrust, finThrust ? finThrust->rho() : 0
    );
    const scalar CD = readDragInput
    (
        dict, "dragCoefficient", finThrust,
        finThrust ? finThrust->hullDragCoefficient() : 0
    );
    const scalar area = readDragInput
    (
        dict, "frontalArea", finThrust, finThrust ? finThrust->hullFrontalArea() : 0
    );
    const surgeTransient::forceLaw drag = [rho, CD, area](const scalar U)
    {
        return 0.5*rho*CD*area*U*mag(U);
    };

    const surgeTransient surge(dict, thrust.law, drag);
    const surgeTransient::solution sol = surge.solve();
    const scalar Us = surge.steadySpeed();
    const surgeTransient::sample& last = sol.history.last();

    printHeading("surgeTransient: M (1 + Ax) dU/dt = T(U) - D(U) (CVODE)");
    Info<< "  thrust " << (finThrust ? "ribbonFin T(U)" : "constant")
        << ", drag D = 1/2 rho CD A U|U| with rho = " << rho << ", CD = "
        << CD << ", A = " << area << nl;
    printQuantity("effective mass M (1 + Ax)", surge.effectiveMass(), "kg");
    printQuantity("steady speed U_s (T = D)", Us, "m/s");
    printQuantity("time constant tau at U_s", surge.timeConstant(), "s");
    for (const surgeTransient::approach& a : sol.approaches)
    {
        char name[64];
        std::snprintf
        (
            name, sizeof(name), "time to within %g %% of U_s", 100*a.tolerance
        );
        if (a.reached)
        {
            printQuantity(name, a.time, "s");
        }
        else
        {
            Info<< "  " << name << ": not reached by endTime "
                << surge.endTime() << " s" << nl;
        }
    }
    printQuantity("U(endTime)/U_s", last.speed/Us);
    printQuantity("distance at endTime", last.distance, "m");
    printQuantity("CVODE steps", sol.steps);

    csvFile csv
    (
        outputDir/"surgeTransient.csv",
        "time,speed,distance,acceleration,thrust,drag"
    );
    const label stride = printStride(sol.history.size());
    Info<< "  History (one sample in " << stride << "; all in the CSV file):"
        << nl;
    printColumnNames({"t [s]", "U [m/s]", "x [m]", "dU/dt", "T [N]", "D [N]"});
    forAll(sol.history, n)
    {
        const surgeTransient::sample& s = sol.history[n];
        csv.row({s.time, s.speed, s.distance, s.acceleration, s.thrust, s.drag});
        if (n % stride == 0)
        {
            printRow
            ({s.time, s.speed, s.distance, s.acceleration, s.thrust, s.drag});
        }
    }

    csvFile summary
    (
        outputDir/"surgeTransientSummary.csv", "quantity,value,unit"
    );
    summary.quantity("effectiveMass", surge.effectiveMass(), "kg");
    summary.quantity("steadySpeed", Us, "m/s");
    summary.quantity("timeConstant", surge.timeConstant(), "s");
    for (const surgeTransient::approach& a : sol.approaches)
    {
        OStringStream name;
        name << "accelerationTime_" << a.tolerance;
        summary.quantity(word(name.str()), a.reached ? a.time : -1, "s");
    }
    summary.quantity("finalSpeed", last.speed, "m/s");
    summary.quantity("finalDistance", last.distance, "m");
    Info<< "Wrote " << csv.name() << " and " << summary.name() << nl;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Reduced-order swimming estimates: elongated-body efficiency, ribbon"
        " fin thrust and efficiency, swimming-number speed and mesh/inlet"
        " values, surge start-up"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption
    (
        "dict", "file", "Read this file instead of system/swimEstimateDict"
    );
    argList::addOption
    (
        "outputDir", "dir",
        "Output directory (default postProcessing/swimEstimate)"
    );

    #include "setRootCase.H"

    const dictionary estimateDict(readEstimateDict(args));
    const fileName outputDir(outputDirectory(args));
    mkDir(outputDir);

    const wordList sections
    ({
        "elongatedBody", "ribbonFin", "swimmingNumber", "surgeTransient"
    });
    bool anySection = false;
    for (const word& section : sections)
    {
        anySection = anySection || estimateDict.isDict(section);
    }
    if (!anySection)
    {
        FatalIOErrorInFunction(estimateDict)
            << "No estimate section in " << estimateDict.name()
            << "; give at least one of " << sections << exit(FatalIOError);
    }

    if (const dictionary* dict = estimateDict.findDict("elongatedBody"))
    {
        elongatedBodySection(*dict, outputDir);
    }

    autoPtr<ribbonFinEstimate> fin;
    if (const dictionary* dict = estimateDict.findDict("ribbonFin"))
    {
        fin = ribbonFinSection(*dict, outputDir);
    }

    if (const dictionary* dict = estimateDict.findDict("swimmingNumber"))
    {
        swimmingNumberSection(*dict, outputDir);
    }

    if (const dictionary* dict = estimateDict.findDict("surgeTransient"))
    {
        surgeTransientSection(*dict, fin.get(), outputDir);
    }

    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
