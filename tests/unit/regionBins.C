/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    regionBins (finRegionLoads' chordwise and spanwise divisions): bin
    bounds and indices of a given range and of the coordinates' extent,
    clamping beyond the range, and the input errors naming the keyword.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "regionBins.H"

using namespace Foam;

TEST_CASE("regionBins: equal bins of a given range, clamped ends", "[regionBins]")
{
    const regionBins bins(swimTest::dict("bins 4; range (0.1 0.5);"), scalarField());
    REQUIRE(bins.size() == 4);
    CHECK(bins.lower(0) == 0.1);
    CHECK(bins.lower(2) == Approx(0.3).epsilon(1e-15));
    CHECK(bins.upper(3) == 0.5);
    CHECK(bins.upper(1) == bins.lower(2));

    CHECK(bins.index(0.15) == 0);
    CHECK(bins.index(0.25) == 1);
    CHECK(bins.index(0.49) == 3);
    // beyond the range: the end bins, so every face has a region
    CHECK(bins.index(-3.0) == 0);
    CHECK(bins.index(0.5) == 3);
    CHECK(bins.index(7.0) == 3);
}

TEST_CASE("regionBins: the default range is the coordinates' extent", "[regionBins]")
{
    const scalarField s({0.3, -0.2, 0.05, 0.8});
    const regionBins bins(swimTest::dict("bins 2;"), s);
    CHECK(bins.lower(0) == -0.2);
    CHECK(bins.upper(1) == 0.8);
    CHECK(bins.index(0.3) == 1);        // 0.3 is the midpoint: upper bin
    CHECK(bins.index(0.29) == 0);
    CHECK(bins.index(-0.2) == 0);
    CHECK(bins.index(0.8) == 1);

    // a flat coordinate (a 2D mesh's empty direction) has one bin
    const regionBins flat(swimTest::dict("bins 1;"), scalarField(3, 0.05));
    CHECK(flat.index(0.05) == 0);
}

TEST_CASE("regionBins: bad input names the keyword", "[regionBins][input]")
{
    const std::string zero = swimTest::fatalMessage([]
    {
        regionBins(swimTest::dict("bins 0;"), scalarField(2, 1.0));
    });
    CHECK(zero.find("bins") != std::string::npos);

    const std::string reversed = swimTest::fatalMessage([]
    {
        regionBins(swimTest::dict("bins 2; range (0.4 0.1);"), scalarField());
    });
    CHECK(reversed.find("range") != std::string::npos);

    const std::string flat = swimTest::fatalMessage([]
    {
        regionBins(swimTest::dict("bins 3;"), scalarField(4, 0.2));
    });
    CHECK(flat.find("bins") != std::string::npos);
}

TEST_CASE("regionBins: 'outside exclude' leaves coordinates beyond the range out", "[regionBins]")
{
    const regionBins bins
    (
        swimTest::dict("bins 2; range (0.06 0.35); outside exclude;"), scalarField()
    );
    CHECK(bins.index(0.0) == -1);
    CHECK(bins.index(-0.2) == -1);
    CHECK(bins.index(0.36) == -1);
    CHECK(bins.index(0.06) == 0);
    CHECK(bins.index(0.35) == 1);
    CHECK(bins.index(0.21) == 1);

    const std::string bad = swimTest::fatalMessage([]
    {
        regionBins(swimTest::dict("bins 2; range (0 1); outside drop;"), scalarField());
    });
    CHECK(bad.find("outside") != std::string::npos);
}
