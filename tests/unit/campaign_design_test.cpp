// Campaign designs (campaign/design.hpp) and their analysis (campaign/main_effects.hpp):
// the variants each design makes, and the main effects, S/N ratios and ANOVA contributions
// of a response computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "grainlab/campaign/design.hpp"
#include "grainlab/campaign/main_effects.hpp"
#include "grainlab/campaign/results_table.hpp"
#include "grainlab/core/errors.hpp"

namespace grainlab::campaign {
namespace {

Factor discrete(const std::string& name, const std::string& key, std::vector<std::string> values) {
    Factor f;
    f.name = name;
    f.key = key;
    for (const auto& v : values) f.levels.push_back({{{key, v}}, v});
    return f;
}

TEST(CampaignDesign, FullFactorialVariesTheFirstFactorSlowest) {
    Design d;
    const std::vector<Factor> factors{discrete("a", "x.a", {"1", "2"}),
                                      discrete("b", "x.b", {"10", "20", "30"})};
    const auto v = make_variants(d, factors, "c.toml");
    ASSERT_EQ(v.size(), 6u);
    EXPECT_EQ(v[0].id, "01");
    EXPECT_EQ(v[5].id, "06");
    EXPECT_EQ(v[1].labels, (std::vector<std::string>{"1", "20"}));
    EXPECT_EQ(v[3].labels, (std::vector<std::string>{"2", "10"}));
    ASSERT_EQ(v[3].overrides.size(), 2u);
    EXPECT_EQ(v[3].overrides[1].text(), "x.b=10");
}

TEST(CampaignDesign, TaguchiTakesTheSmallestArrayAndItsColumnsInOrder) {
    Design d;
    d.kind = DesignKind::taguchi;
    std::vector<Factor> factors;
    for (const char* n : {"sigma", "mu", "cu", "e"})
        factors.push_back(discrete(n, std::string("k.") + n, {"1", "2", "3"}));
    const auto v = make_variants(d, factors, "c.toml");
    EXPECT_EQ(d.array, "L9");
    ASSERT_EQ(v.size(), 9u);
    EXPECT_EQ(v[4].levels, (std::vector<int>{1, 1, 2, 0}));  // L9 row 5: 2 2 3 1
    factors.push_back(discrete("two", "k.two", {"a", "b"}));
    Design mixed;
    mixed.kind = DesignKind::taguchi;
    const auto m = make_variants(mixed, factors, "c.toml");
    EXPECT_EQ(mixed.array, "L18");
    EXPECT_EQ(m.size(), 18u);
    Design named;
    named.kind = DesignKind::taguchi;
    named.array = "L9";
    EXPECT_THROW(make_variants(named, factors, "c.toml"), InputError);  // L9 has no 2-level column
}

TEST(CampaignDesign, ATableRowMustNameALevelOfEachFactor) {
    Design d;
    d.kind = DesignKind::table;
    d.rows = {{0, 1}, {1, 0}};
    const std::vector<Factor> factors{discrete("a", "x.a", {"1", "2"}),
                                      discrete("b", "x.b", {"10", "20"})};
    EXPECT_EQ(make_variants(d, factors, "c.toml").size(), 2u);
    d.rows = {{0, 2}};
    try {
        make_variants(d, factors, "c.toml");
        ADD_FAILURE() << "a level 3 of a 2-level factor was accepted";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "c.toml: campaign.rows[0][1]: expected a level number from 1 to 2 "
                               "of factor 'b', found 3");
    }
    d.rows = {{0}};
    EXPECT_THROW(make_variants(d, factors, "c.toml"), InputError);
}

// McKay et al. 1979: each of the n strata of each factor's range holds exactly one value.
TEST(CampaignDesign, LatinHypercubePutsOneValueInEachStratum) {
    Design d;
    d.kind = DesignKind::latin_hypercube;
    d.samples = 10;
    d.seed = 7;
    Factor linear{"kn", {}, "m.kn", 1e5, 2e5, "N/m", false};
    Factor logarithmic{"mu", {}, "m.mu", 0.01, 1.0, "", true};
    const auto v = make_variants(d, {linear, logarithmic}, "c.toml");
    ASSERT_EQ(v.size(), 10u);
    std::set<int> strata_linear, strata_log;
    for (const auto& variant : v) {
        const double kn = std::stod(variant.labels[0]), mu = std::stod(variant.labels[1]);
        strata_linear.insert(static_cast<int>((kn - 1e5) / 1e4));
        strata_log.insert(static_cast<int>(std::log10(mu / 0.01) / 0.2));
        EXPECT_EQ(variant.overrides[0].value, "\"" + variant.labels[0] + " N/m\"");
        EXPECT_EQ(variant.overrides[1].value, variant.labels[1]);
    }
    EXPECT_EQ(strata_linear.size(), 10u);
    EXPECT_EQ(strata_log.size(), 10u);
    EXPECT_EQ(make_variants(d, {linear, logarithmic}, "c.toml")[3].labels, v[3].labels)
        << "the same seed gives the same variants";
}

// Two 2-level factors in a full factorial, y = 10, 12, 20, 26 for (a, b) = (1,1), (1,2),
// (2,1), (2,2): mean 17; a's level means 11 and 23 (SS = 2 x 2 x 36 = 144), b's 15 and 19
// (SS = 16); SS_T = 49 + 25 + 9 + 81 = 164, so a explains 87.80 %, b 9.76 %, the
// interaction (not modelled) 2.44 %. Larger-the-better S/N of a's first level:
// mean of 20 log10(10) and 20 log10(12) = 20.7918 dB.
TEST(CampaignAnalysis, MainEffectsSignalToNoiseAndContributionsByHand) {
    Design d;
    const std::vector<Factor> factors{discrete("a", "x.a", {"1", "2"}),
                                      discrete("b", "x.b", {"1", "2"})};
    const auto variants = make_variants(d, factors, "c.toml");
    const std::vector<std::optional<double>> y{10.0, 12.0, 20.0, 26.0};
    const ResponseAnalysis r = analyse_response("y", y, variants, factors, SignalToNoise::larger);
    EXPECT_DOUBLE_EQ(r.mean, 17.0);
    EXPECT_DOUBLE_EQ(r.total_sum_of_squares, 164.0);
    EXPECT_DOUBLE_EQ(r.factors[0].levels[0].mean, 11.0);
    EXPECT_DOUBLE_EQ(r.factors[0].levels[1].mean, 23.0);
    EXPECT_DOUBLE_EQ(r.factors[0].range, 12.0);
    EXPECT_DOUBLE_EQ(r.factors[0].sum_of_squares, 144.0);
    EXPECT_NEAR(r.factors[0].contribution_percent, 87.8049, 1e-4);
    EXPECT_NEAR(r.factors[1].contribution_percent, 9.7561, 1e-4);
    EXPECT_NEAR(r.error_percent, 2.4390, 1e-4);
    EXPECT_NEAR(r.factors[0].levels[0].signal_to_noise_db,
                0.5 * (20.0 * std::log10(10.0) + 20.0 * std::log10(12.0)), 1e-12);
    const ResponseAnalysis s = analyse_response("y", y, variants, factors, SignalToNoise::smaller);
    EXPECT_NEAR(s.factors[0].levels[1].signal_to_noise_db,
                -0.5 * (20.0 * std::log10(20.0) + 20.0 * std::log10(26.0)), 1e-12);
    // Nominal the best over a's second level: mean 23, s^2 = 18.
    const ResponseAnalysis n = analyse_response("y", y, variants, factors, SignalToNoise::nominal);
    EXPECT_NEAR(n.factors[0].levels[1].signal_to_noise_db, 10.0 * std::log10(23.0 * 23.0 / 18.0), 1e-12);
    // A failed variant is left out: a's first level then rests on one run.
    const ResponseAnalysis missing = analyse_response("y", {std::nullopt, 12.0, 20.0, 26.0},
                                                      variants, factors, SignalToNoise::larger);
    EXPECT_EQ(missing.runs, 3u);
    EXPECT_EQ(missing.factors[0].levels[0].runs, 1u);
    EXPECT_DOUBLE_EQ(missing.factors[0].levels[0].mean, 12.0);
}

// A level written as an array or with quotes is one CSV field (results.csv, main_effects.csv).
TEST(CampaignCsv, FieldsWithCommasOrQuotesAreQuoted) {
    EXPECT_EQ(csv_field("400 mm"), "400 mm");
    EXPECT_EQ(csv_field("[ '160 mm', '180 mm' ]"), "\"[ '160 mm', '180 mm' ]\"");
    EXPECT_EQ(csv_field("say \"a\""), "\"say \"\"a\"\"\"");
}

}  // namespace
}  // namespace grainlab::campaign
