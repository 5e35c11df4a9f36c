// Quantities with units: conversion to SI (exactly rounded), dimensions, and the errors.
#include <gtest/gtest.h>

#include <string>

#include "grainlab/io/did_you_mean.hpp"
#include "grainlab/io/units.hpp"

namespace grainlab::io {
namespace {

namespace dim = dimension;

struct Case {
    const char* text;
    double si;
    Dimension d;
};

TEST(UnitsParser, ConvertsToSiAndKeepsTheDimension) {
    const Case cases[] = {
        {"500 kPa", 5e5, dim::pressure},
        {"0.2 mm", 2e-4, dim::length},
        {"29 GPa", 29e9, dim::pressure},
        {"29.17 GPa", 29.17e9, dim::pressure},
        {"2650 kg/m3", 2650, dim::density},
        {"1 /s", 1.0, dim::rate},
        {"1/s", 1.0, dim::rate},
        {"2e-7 s", 2e-7, dim::time},
        {"2E-7s", 2e-7, dim::time},
        {"0.1 m/s", 0.1, dim::speed},
        {"9.81 m/s2", 9.81, dim::acceleration},
        {"-9.81 m/s^2", -9.81, dim::acceleration},
        {"9.81 m s-2", 9.81, dim::acceleration},
        {"3e6 N/m", 3e6, dim::stiffness},
        {"20 mm/s", 0.02, dim::speed},
        {"1 ms", 1e-3, dim::time},
        {"5 um", 5e-6, dim::length},
        {"5 \xC2\xB5m", 5e-6, dim::length},
        {"1 g/cm3", 1000.0, dim::density},
        {"2.65 g/cm^3", 2650.0, dim::density},
        {"1 bar", 1e5, dim::pressure},
        {"1 kN", 1e3, dim::force},
        {"3 J", 3.0, dim::energy},
        {"+3 mm", 3e-3, dim::length},
        {".5 m", 0.5, dim::length},
        {"1e-3", 1e-3, dim::none},
        {"  42  ", 42.0, dim::none},
        {"10 rad/s", 10.0, dim::rate},
        {"50 Hz", 50.0, dim::rate},
        {"1 N*m", 1.0, dim::energy},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        const Quantity q = parse_quantity(c.text);
        // Units are powers of ten applied to the decimal text, so the result is the double
        // nearest the exact value: equal, not merely close.
        EXPECT_EQ(q.value, c.si);
        EXPECT_EQ(q.dimension, c.d);
    }
}

TEST(UnitsParser, RejectsMalformedText) {
    const char* bad[] = {"",        "abc",  "kPa",   "1 kPaa", "1 m/",  "1 m//s", "1 m^", "1 m^x",
                         "1e400 m", "1 m$", "1 min", "1 m^0",  "- 1 m", "1 e",    "1 sec"};
    for (const char* text : bad) {
        SCOPED_TRACE(text);
        EXPECT_THROW(parse_quantity(text), QuantitySyntaxError);
    }
}

TEST(UnitsParser, RefusesAPowerBeyondTheDimensionsRange) {
    auto repeated = [](const char* factor, int times) {
        std::string text = "1";
        for (int k = 0; k < times; ++k) text += factor;
        return text;
    };
    EXPECT_EQ(parse_quantity(repeated(" m^9", 14) + " m").dimension, (Dimension{0, 127, 0}));
    // 28 x 9 + 5 = 257 would wrap around to 1 in 8 bits: the text once read as a length.
    for (const std::string& text :
         {repeated(" m^9", 14) + " m^2", repeated(" m^9", 28) + " m^5", repeated(" /s^9", 15)}) {
        SCOPED_TRACE(text);
        try {
            parse_quantity(text);
            FAIL() << "no error";
        } catch (const QuantitySyntaxError& e) {
            EXPECT_NE(std::string(e.what()).find("to a power beyond the range"), std::string::npos)
                << e.what();
        }
    }
}

TEST(UnitsParser, NamesTheUnknownUnit) {
    try {
        parse_quantity("2650 kgg/m3");
        FAIL() << "no error";
    } catch (const QuantitySyntaxError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown unit 'kgg'"), std::string::npos) << e.what();
    }
}

TEST(UnitsParser, DescribesDimensions) {
    EXPECT_EQ(describe(dim::pressure), "a pressure (Pa)");
    EXPECT_EQ(describe(dim::acceleration), "an acceleration (m/s2)");
    EXPECT_EQ(describe(dim::none), "a plain number");
    EXPECT_EQ(si_unit(dim::density), "kg/m3");
    EXPECT_EQ(si_unit(dim::rate), "1/s");
    EXPECT_EQ(si_unit(Dimension{1, 2, -3}), "kg m2/s3");
    EXPECT_EQ(describe(Dimension{1, 2, -3}), "a quantity in kg m2/s3");
}

TEST(DidYouMean, EditDistanceCountsSwapsAsOneEdit) {
    EXPECT_EQ(edit_distance("time_step", "time_step"), 0u);
    EXPECT_EQ(edit_distance("tim_step", "time_step"), 1u);
    EXPECT_EQ(edit_distance("snad", "sand"), 1u);
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
    EXPECT_EQ(edit_distance("", "abc"), 3u);
}

TEST(DidYouMean, SuggestsOnlyPlausibleTypos) {
    const std::vector<std::string> keys{"law", "time_step", "time_step_safety", "seed"};
    EXPECT_EQ(closest_match("tim_step", keys).value_or(""), "time_step");
    EXPECT_EQ(closest_match("Seed", keys).value_or(""), "seed");
    EXPECT_FALSE(closest_match("gravity", keys).has_value());
}

}  // namespace
}  // namespace grainlab::io
