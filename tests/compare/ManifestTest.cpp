// SPDX-License-Identifier: MIT
#include "BenchReport.h"
#include "BenchRun.h"
#include "Manifest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace osgPov::bench;
namespace fs = std::filesystem;

namespace
{

/// A folder of empty scenes: a.pov, sub/b.pov, sub/c.pov and a non-scene.
class ManifestTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        dir = fs::temp_directory_path() /
              ("osgpov_manifest_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir);
        fs::create_directories(dir / "sub");
        for (const char* f : {"a.pov", "sub/c.pov", "sub/b.pov", "sub/notes.txt"})
        {
            std::ofstream(dir / f) << "\n";
        }
    }
    void TearDown() override { fs::remove_all(dir); }

    bool parse(const std::string& text)
    {
        entries.clear();
        error.clear();
        return parseManifest(text, dir.string(), "m.manifest", entries, error);
    }

    fs::path dir;
    std::vector<ManifestEntry> entries;
    std::string error;
};

} // namespace

TEST_F(ManifestTest, ScenesWithOptionsAndComments)
{
    ASSERT_TRUE(parse("# the scenes\n\n a.pov --shadows off -D R=2.5 -L sub  # a comment\n"))
        << error;
    ASSERT_EQ(entries.size(), 1u);
    const ManifestEntry& e = entries[0];
    EXPECT_EQ(e.scene, fs::absolute(dir / "a.pov").string());
    EXPECT_EQ(e.label, "a.pov");
    EXPECT_EQ(e.povviewArgs, (std::vector<std::string>{"--shadows", "off"}));
    ASSERT_EQ(e.declares.size(), 1u);
    EXPECT_EQ(e.declares[0].first, "R");
    EXPECT_EQ(e.declares[0].second, 2.5);
    ASSERT_EQ(e.libraryPaths.size(), 1u);
    EXPECT_EQ(e.libraryPaths[0], (dir / "sub").string());
    EXPECT_EQ(e.where, "m.manifest:3");
    EXPECT_TRUE(e.knob.empty());
}

TEST_F(ManifestTest, AFolderListsItsScenesSortedWithLabelsBelowIt)
{
    ASSERT_TRUE(parse("sub/ --shadow-map-size 512\n")) << error;
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].label, "b.pov");
    EXPECT_EQ(entries[1].label, "c.pov");
    EXPECT_EQ(entries[1].povviewArgs, (std::vector<std::string>{"--shadow-map-size", "512"}));
}

TEST_F(ManifestTest, KnobValuesInOrder)
{
    ASSERT_TRUE(parse("a.pov --knob shadow-map-size=256,1024,64\n")) << error;
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0].knob, "--shadow-map-size");
    EXPECT_EQ(entries[0].knobValues, (std::vector<std::string>{"256", "1024", "64"}));
}

TEST_F(ManifestTest, MistakesNameTheLine)
{
    EXPECT_FALSE(parse("a.pov\nmissing.pov\n"));
    EXPECT_NE(error.find("m.manifest:2: no scene or folder"), std::string::npos) << error;
    EXPECT_FALSE(parse("a.pov --frobnicate 3\n"));
    EXPECT_NE(error.find("m.manifest:1: unknown option '--frobnicate'"), std::string::npos)
        << error;
    EXPECT_FALSE(parse("a.pov --knob colour=1,2\n"));
    EXPECT_NE(error.find("--knob expects"), std::string::npos) << error;
    EXPECT_FALSE(parse("a.pov --knob shadow-map-size=256,,512\n"));
    EXPECT_NE(error.find("empty value"), std::string::npos) << error;
    EXPECT_FALSE(parse("a.pov -D R\n"));
    EXPECT_NE(error.find("-D expects NAME=NUMBER"), std::string::npos) << error;
    EXPECT_FALSE(parse("a.pov --shadows\n"));
    EXPECT_NE(error.find("needs a value"), std::string::npos) << error;
}

TEST(BenchReport, DistributionByNearestRank)
{
    const Distribution d = distributionOf({5, 1, 4, 2, 3, 10, 9, 8, 7, 6});
    EXPECT_EQ(d.count, 10u);
    EXPECT_EQ(d.min, 1);
    EXPECT_EQ(d.p10, 1);
    EXPECT_EQ(d.median, 5);
    EXPECT_EQ(d.p90, 9);
    EXPECT_EQ(d.max, 10);
    EXPECT_EQ(distributionOf({}).count, 0u);
}

TEST(BenchReport, StatusesFromComparisons)
{
    osgPov::compare::ComparisonReport r;
    std::string message;
    r.ok = true;
    EXPECT_EQ(classify(r, message), RunStatus::Rendered);
    r.osgStats = {{"not_rendered", {{"fog", 1}}}};
    EXPECT_EQ(classify(r, message), RunStatus::RenderedWithWarnings);
    r.ok = false;
    r.failedStep = osgPov::compare::FailedStep::Povview;
    r.diagnostic = "a.pov:3:5: error: bad";
    r.error = "povview failed:\nlog";
    EXPECT_EQ(classify(r, message), RunStatus::Diagnosed);
    EXPECT_EQ(message, "a.pov:3:5: error: bad");
    r.diagnostic.clear();
    r.error = "povview crashed (signal 11)";
    EXPECT_EQ(classify(r, message), RunStatus::Failed);
    r.timedOut = true;
    EXPECT_EQ(classify(r, message), RunStatus::TimedOut);
    r.timedOut = false;
    r.failedStep = osgPov::compare::FailedStep::Povray;
    EXPECT_EQ(classify(r, message), RunStatus::PovrayFailed);
}

TEST(BenchReport, LargestErrorsFirstAndOnlyComparedRuns)
{
    std::vector<BenchRun> runs(3);
    runs[0].id = "good";
    runs[0].status = RunStatus::Rendered;
    runs[0].report.metrics.psnr = 45;
    runs[1].id = "stopped";
    runs[1].status = RunStatus::Diagnosed;
    runs[2].id = "bad";
    runs[2].status = RunStatus::RenderedWithWarnings;
    runs[2].report.metrics.psnr = 21;
    for (BenchRun& r : runs)
    {
        r.label = r.id;
    }
    const std::vector<const BenchRun*> sorted = byError(runs);
    ASSERT_EQ(sorted.size(), 2u);
    EXPECT_EQ(sorted[0]->id, "bad");
    EXPECT_EQ(sorted[1]->id, "good");
    const nlohmann::json j = reportJson(runs, ReportContext{"m", {}, {}});
    EXPECT_EQ(j.at("summary").at("by_status").at("diagnosed"), 1);
    EXPECT_EQ(j.at("summary").at("largest_errors"), (nlohmann::json{"bad", "good"}));
    EXPECT_FALSE(j.at("runs").at(1).contains("psnr_db"));
    const std::string md = reportMarkdown(runs, ReportContext{"m", {}, {}});
    EXPECT_NE(md.find("| stopped | diagnosed |"), std::string::npos) << md;
}
