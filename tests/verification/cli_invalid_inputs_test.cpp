// Every scenario in tests/verification/invalid_inputs/ is invalid in one way, stated in its
// header as one or more "# expect: TEXT" lines. Run through the real binary, each must exit
// with status 2, say TEXT on stderr in one message, and leave no summary.json that claims
// to be complete, nor any finished time series. `grainlab check` must refuse it too.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;

const fs::path corpus_dir = fs::path(GRAINLAB_SOURCE_DIR) / "tests/verification/invalid_inputs";

struct Outcome {
    int status = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs grainlab with `args` from `cwd`, capturing its exit status, stdout and stderr.
Outcome grainlab(const std::string& args, const fs::path& cwd, const fs::path& scratch) {
    const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
    const std::string command = "cd \"" + cwd.string() + "\" && \"" GRAINLAB_BINARY "\" " + args +
                                " >\"" + out.string() + "\" 2>\"" + err.string() + "\"";
    const int raw = std::system(command.c_str());
    Outcome o;
    o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    o.out = slurp(out);
    o.err = slurp(err);
    return o;
}

class Scratch {
  public:
    explicit Scratch(const std::string& name)
        : path_(fs::temp_directory_path() /
                ("grainlab-cli-" + std::to_string(getpid()) + "-" + name)) {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~Scratch() { fs::remove_all(path_); }
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

std::vector<std::string> corpus() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(corpus_dir))
        if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<std::string> expectations(const fs::path& file) {
    std::vector<std::string> expected;
    std::ifstream in(file);
    const std::string tag = "# expect: ";
    for (std::string line; std::getline(in, line);)
        if (line.rfind(tag, 0) == 0) expected.push_back(line.substr(tag.size()));
    return expected;
}

class InvalidInput : public ::testing::TestWithParam<std::string> {};

TEST_P(InvalidInput, ExitsWithStatus2AndNamesTheProblem) {
    const std::string name = GetParam();
    const fs::path file = corpus_dir / (name + ".toml");
    const auto expected = expectations(file);
    ASSERT_FALSE(expected.empty()) << file << " has no '# expect:' line";

    Scratch scratch(name);
    const fs::path outdir = scratch.path() / "out";
    fs::create_directories(outdir);
    // A complete summary from an earlier run must not survive a failed one.
    std::ofstream(outdir / "summary.json") << R"({"status": "complete"})";

    const Outcome run = grainlab("run " + name + ".toml -o \"" + outdir.string() + "\"", corpus_dir,
                                 scratch.path());
    EXPECT_EQ(run.status, 2) << run.err;
    for (const auto& text : expected)
        EXPECT_NE(run.err.find(text), std::string::npos)
            << "stderr lacks: " << text << "\nstderr: " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "one message: " << run.err;
    EXPECT_EQ(run.err.rfind("grainlab: error: ", 0), 0u) << run.err;

    ASSERT_TRUE(fs::exists(outdir / "summary.json"));
    const auto summary = nlohmann::json::parse(slurp(outdir / "summary.json"));
    EXPECT_EQ(summary.at("status"), "failed");
    EXPECT_EQ(summary.at("exit_status"), 2);
    EXPECT_NE(summary.at("error").get<std::string>().find(expected.front()), std::string::npos);
    for (const auto& entry : fs::directory_iterator(outdir))
        EXPECT_NE(entry.path().extension(), ".csv") << entry.path();

    const Outcome check = grainlab("check " + name + ".toml", corpus_dir, scratch.path());
    EXPECT_EQ(check.status, 2) << check.err;
    EXPECT_NE(check.err.find(expected.front()), std::string::npos) << check.err;
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidInput, ::testing::ValuesIn(corpus()),
                         [](const auto& info) { return info.param; });

TEST(CommandLine, VersionUsageAndMissingFiles) {
    Scratch scratch("usage");
    const Outcome version = grainlab("--version", scratch.path(), scratch.path());
    EXPECT_EQ(version.status, 0);
    EXPECT_EQ(version.out, "grainlab " GRAINLAB_VERSION "\n");

    EXPECT_EQ(grainlab("", scratch.path(), scratch.path()).status, 2);
    EXPECT_EQ(grainlab("run", scratch.path(), scratch.path()).status, 2);
    EXPECT_EQ(grainlab("run x.toml", scratch.path(), scratch.path()).status, 2);  // no -o
    EXPECT_EQ(grainlab("frobnicate", scratch.path(), scratch.path()).status, 2);

    const Outcome absent = grainlab("run absent.toml -o out", scratch.path(), scratch.path());
    EXPECT_EQ(absent.status, 2);
    EXPECT_NE(absent.err.find("absent.toml: cannot read the scenario file: no file at absent.toml"),
              std::string::npos)
        << absent.err;
    EXPECT_EQ(grainlab("check absent.toml", scratch.path(), scratch.path()).status, 2);
}

// Issue 22 #13: paths that are not files (a folder, a loop of symbolic links) are input
// errors naming the key and why, not a library's words; so are a folder given as the
// scenario and a summary.json that is not a grainlab run's given to --resume.
TEST(CommandLine, PathsThatAreNotFiles) {
    Scratch scratch("paths");
    const fs::path dir = scratch.path();
    fs::create_symlink("loop_b", dir / "loop_a");
    fs::create_symlink("loop_a", dir / "loop_b");
    fs::create_directories(dir / "folder.stl");
    const std::string head = slurp(fs::path(corpus_dir) / "missing_stages.toml");
    const std::string stage = "\n[[stages]]\nname = \"run\"\nsteps = 10\n";
    struct Case {
        std::string name, sample, extra, expected;
    };
    for (const Case& c : std::vector<Case>{
             {"csv_loop", "csv = \"loop_a\"", "",
              "sample.csv: expected an existing particle file (relative to the scenario), found "
              "\"loop_a\" ("},
             {"state_loop", "state = \"loop_a\"", "",
              "sample.state: expected an existing state file (relative to the scenario), found "
              "\"loop_a\" ("},
             {"csv_folder", "csv = \".\"", "", "is a folder, not a file)"},
             {"stl_folder", "csv = \"p.csv\"", "\n[[meshes]]\nname = \"m\"\nstl = \"folder.stl\"\n",
              "meshes[0].stl: expected an existing STL file (relative to the scenario), found "
              "\"folder.stl\" ("},
         }) {
        std::string text = head;
        const auto at = text.find("[sample.gas]");
        ASSERT_NE(at, std::string::npos);
        text = text.substr(0, at) + "[sample]\n" + c.sample + "\n" + c.extra + stage;
        std::ofstream(dir / (c.name + ".toml")) << text;
        std::ofstream(dir / "p.csv") << "x,y,z,r\n0.005,0.005,0.005,0.001\n";
        for (const char* command : {"check ", "run --no-report -o out_"}) {
            const std::string args = std::string(command) +
                                     (command[0] == 'c' ? c.name + ".toml" : c.name + " " + c.name + ".toml");
            const Outcome o = grainlab(args, dir, dir);
            EXPECT_EQ(o.status, 2) << c.name << ": " << o.err;
            EXPECT_NE(o.err.find(c.expected), std::string::npos) << c.name << ": " << o.err;
        }
    }
    const Outcome folder = grainlab("check .", dir, dir);
    EXPECT_EQ(folder.status, 2);
    EXPECT_NE(folder.err.find(".: cannot read the scenario file: . is a folder, not a file"),
              std::string::npos)
        << folder.err;
    // A summary of something else (no scenario_path) given to --resume.
    fs::create_directories(dir / "foreign");
    std::ofstream(dir / "foreign/summary.json") << R"({"status": "interrupted"})";
    const Outcome foreign = grainlab("run --resume foreign", dir, dir);
    EXPECT_EQ(foreign.status, 2);
    EXPECT_NE(foreign.err.find("foreign/summary.json: scenario_path: missing or of the wrong "
                               "type; not the summary of a grainlab run to resume"),
              std::string::npos)
        << foreign.err;
}

// A sample too large for the machine's memory is refused before it is built, with the
// estimate (2 kB per particle), not found as std::bad_alloc.
TEST(CommandLine, ASampleBeyondTheMachinesMemoryIsRefused) {
    const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) *
                          static_cast<double>(sysconf(_SC_PAGE_SIZE));
    if (memory > 1.5e11) GTEST_SKIP() << "this machine could hold 1e8 particles";
    Scratch scratch("memory");
    const Outcome o = grainlab("check \"" GRAINLAB_SOURCE_DIR
                               "/examples/oedometer_k0.toml\" --set sample.gas.count=100000000",
                               scratch.path(), scratch.path());
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("sample.gas.count: expected a sample that fits in this machine's "
                         "memory"),
              std::string::npos)
        << o.err;
    EXPECT_NE(o.err.find("found 100000000 particles, about 205 GB"), std::string::npos) << o.err;
}

// --set KEY=VALUE: a bad override is an input error naming the option and the key path; a
// good one is validated as if the file said it.
TEST(CommandLine, ScenarioOverrides) {
    Scratch scratch("overrides");
    const std::string example = "check \"" GRAINLAB_SOURCE_DIR "/examples/oedometer_k0.toml\"";
    struct Case {
        std::string set, expected;
    };
    for (const Case& c : std::vector<Case>{
             {"sample.gas.count", "--set sample.gas.count: expected KEY=VALUE"},
             {"=3", "expected KEY=VALUE"},
             {"sample.gass.count=3",
              "sample.gass.count: expected a table at sample.gass, found none"},
             {"stages[7].steps=3", "expected stages[7] to exist, found 3 tables"},
             {"stages.steps=3", "expected a table at stages, found an array of 3 values"},
             {"sample.gas.count=three", "expected a TOML value"},
             // Validated by the scenario reader, which names the key path.
             {"sample.gas.count=-3", "sample.gas.count: expected"},
             {"sample.gas.cout=3", "sample.gas.cout"},
             {"stages[99999999999999999999999].steps=3",
              "expected an index such as stages[1] (at most 9 digits), found "
              "\"stages[99999999999999999999999]\""},
         }) {
        const Outcome o =
            grainlab(example + " --set '" + c.set + "'", scratch.path(), scratch.path());
        EXPECT_EQ(o.status, 2) << c.set << ": " << o.err;
        EXPECT_NE(o.err.find(c.expected), std::string::npos) << c.set << ": " << o.err;
    }
    const Outcome fine =
        grainlab(example + " --set sample.gas.count=250", scratch.path(), scratch.path());
    EXPECT_EQ(fine.status, 0) << fine.err;
    EXPECT_NE(fine.out.find("valid: 250 particles"), std::string::npos) << fine.out;
}

}  // namespace
