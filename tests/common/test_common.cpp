#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"
#include "annsph/common/json_reader.hpp"
#include "test_nets.hpp"

using namespace annsph;

TEST(AtomicFile, FailedWriteLeavesTheOldFile) {
  const auto dir = annsph::test::temp_dir("atomic");
  const auto p = dir / "out.txt";
  write_text_atomically(p, [](std::ostream& o) { o << "old\n"; });
  EXPECT_THROW(write_text_atomically(p, [](std::ostream& o) {
                 o << "half";
                 throw InputError("interrupted");
               }),
               InputError);
  EXPECT_EQ(read_text_file(p), "old\n");
  size_t files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
}

TEST(JsonReader, ErrorsNameFileAndPath) {
  const nlohmann::json j = {{"rod", {{"length_m", -1.0}, {"lenght", 2}}}, {"name", "x"}};
  const JsonReader r(j, "scene.json");
  try {
    r.child("rod").positive("length_m");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "scene.json: /rod/length_m: expected a positive number, got -1.0");
  }
  try {
    r.child("rod").reject_unknown({"length_m"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/rod/lenght: unknown key"), std::string::npos) << e.what();
  }
  EXPECT_EQ(r.one_of("name", {"x", "y"}), "x");
  EXPECT_THROW(r.one_of("name", {"y"}), InputError);
  EXPECT_EQ(r.number("missing", 3.0), 3.0);
  EXPECT_THROW(r.number("missing"), InputError);
  const auto dir = annsph::test::temp_dir("json");
  std::ofstream(dir / "bad.json") << "{\n  \"a\": 1,\n  \"b\": ]\n}\n";
  try {
    JsonReader::parse_file((dir / "bad.json").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json:3:"), std::string::npos) << e.what();
  }
}

TEST(Hdf5, DatasetsUnitsAndStreaming) {
  const auto dir = annsph::test::temp_dir("h5");
  const std::string p = (dir / "x.h5").string();
  {
    auto f = h5::File::create(p);
    f.write("/g/a", {1, 2, 3}, "Pa");
    f.create_extendible("/s", "K");
    const double v[2] = {4, 5};
    f.append("/s", v, 2);
    f.append("/s", v, 1);
    f.set_attr("/", "note", "hello");
  }
  const auto f = h5::File::open_read(p);
  EXPECT_EQ(f.read("/g/a"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(f.attr_string("/g/a", "units"), "Pa");
  EXPECT_EQ(f.read("/s"), (std::vector<double>{4, 5, 4}));
  EXPECT_EQ(f.attr_string("/", "note"), "hello");
  EXPECT_TRUE(f.exists("/g/a"));
  EXPECT_FALSE(f.exists("/g/b/c"));
  EXPECT_THROW(f.read("/nope"), InputError);
  EXPECT_THROW(h5::File::open_read((dir / "none.h5").string()), InputError);
}

TEST(JsonReader, DuplicateKeysAreErrorsNamingTheirPath) {
  EXPECT_NO_THROW(JsonReader::parse_text(R"({"a": {"b": 1}, "c": [{"b": 1}, {"b": 2}]})", "x.json"));
  try {
    JsonReader::parse_text(R"({"a": 1, "c": [{"b": 1}, {"d": 2, "d": 3}]})", "x.json");
    FAIL() << "duplicate accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "x.json: /c/1/d: key given twice in the same object");
  }
}

TEST(JsonReader, NumberBeyondADoubleNamesTheFile) {
  try {
    JsonReader::parse_text(R"({"end_time_s": 1e999})", "scene.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.json: invalid JSON"), std::string::npos) << e.what();
  }
}

TEST(JsonReader, HugeTokensAreShortenedInErrors) {
  const std::string huge(200000, 'x');
  try {
    JsonReader::parse_text("{\"k\": " + huge + "}", "big.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 1000u);
  }
  const nlohmann::json j = {{"k", huge}};
  try {
    JsonReader(j, "big.json").number("k");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 1000u);
    EXPECT_NE(std::string(e.what()).find("(200002 bytes)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(shorten("a\nb"), "a\\x0ab");
}

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
int temp_files_in(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().filename().string().find(".tmp.") != std::string::npos;
  return n;
}
}  // namespace

TEST(OutputFile, RefusesToReplaceADeviceOrADirectory) {
  EXPECT_THROW(write_text_atomically("/dev/null", [](std::ostream& o) { o << "x"; }), InputError);
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
  const auto dir = annsph::test::temp_dir("outdev");
  std::filesystem::create_symlink("/dev/null", dir / "link");
  EXPECT_THROW(write_text_atomically(dir / "link", [](std::ostream& o) { o << "x"; }), InputError);
  std::filesystem::create_directory(dir / "sub");
  EXPECT_THROW(write_text_atomically(dir / "sub", [](std::ostream& o) { o << "x"; }), InputError);
  EXPECT_THROW(write_text_atomically("", [](std::ostream& o) { o << "x"; }), InputError);
  EXPECT_EQ(temp_files_in(dir), 0);
}

TEST(OutputFile, PlantedTempNameSymlinksAreNotFollowed) {
  const auto dir = annsph::test::temp_dir("outlink");
  std::ofstream(dir / "victim") << "precious\n";
  // the old scheme's predictable names, and a few others
  for (const std::string& n : std::vector<std::string>{".out.txt.tmp." + std::to_string(::getpid()), ".out.txt.tmp", ".out.txt.tmp.XXXXXX"})
    std::filesystem::create_symlink(dir / "victim", dir / n);
  write_text_atomically(dir / "out.txt", [](std::ostream& o) { o << "new\n"; });
  EXPECT_EQ(slurp(dir / "victim"), "precious\n");
  EXPECT_EQ(slurp(dir / "out.txt"), "new\n");
  EXPECT_EQ(std::filesystem::status(dir / "out.txt").permissions() & std::filesystem::perms::owner_read,
            std::filesystem::perms::owner_read);
}

TEST(OutputFile, AppendStreamsAndLibraryLogsRefuseAPlantedSymlink) {
  const auto dir = annsph::test::temp_dir("outappend");
  std::ofstream(dir / "victim") << "precious\n";
  std::filesystem::create_symlink(dir / "victim", dir / "timeseries.csv");
  std::filesystem::create_symlink(dir / "victim", dir / "reference.log");
  EXPECT_THROW(open_output_stream(dir / "timeseries.csv", false), InputError);
  EXPECT_THROW(open_output_stream(dir / "timeseries.csv", true), InputError);
  EXPECT_THROW(prepare_output_file(dir / "reference.log"), InputError);
  EXPECT_EQ(slurp(dir / "victim"), "precious\n");
  {
    auto s = open_output_stream(dir / "ts.csv", false);
    *s << "a\n";
  }
  {
    auto s = open_output_stream(dir / "ts.csv", true);
    *s << "b\n";
  }
  EXPECT_EQ(slurp(dir / "ts.csv"), "a\nb\n");
}

TEST(OutputFile, OutputEqualToAnInputIsRefused) {
  const auto dir = annsph::test::temp_dir("outsame");
  std::ofstream(dir / "in.csv") << "rho,E\n";
  std::filesystem::create_symlink(dir / "in.csv", dir / "alias.csv");
  EXPECT_THROW(refuse_output_equal_to_input("--out", dir / "in.csv", {{"--in", dir / "in.csv"}}), InputError);
  EXPECT_THROW(refuse_output_equal_to_input("--out", dir / "alias.csv", {{"--in", dir / "in.csv"}}), InputError);
  EXPECT_THROW(refuse_output_equal_to_input("--out", dir / "." / "in.csv", {{"--in", dir / "in.csv"}}), InputError);
  EXPECT_NO_THROW(refuse_output_equal_to_input("--out", dir / "out.csv", {{"--in", dir / "in.csv"}}));
}

TEST(OutputFile, ReadingADeviceIsRefusedNotEndless) {
  EXPECT_THROW(read_text_file("/dev/zero"), InputError);
  const auto dir = annsph::test::temp_dir("readdir");
  EXPECT_THROW(read_text_file(dir), InputError);
}

TEST(OutputFile, SigtermAndSigintRemoveTheTemporaryFile) {
  for (const int sig : {SIGTERM, SIGINT}) {
    const auto dir = annsph::test::temp_dir("outsig" + std::to_string(sig));
    const pid_t pid = ::fork();
    if (pid == 0) {
      write_text_atomically(dir / "out.txt", [sig](std::ostream& o) {
        o << "half";
        o.flush();
        ::raise(sig);
      });
      ::_exit(0);
    }
    int st = 0;
    ::waitpid(pid, &st, 0);
    EXPECT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == sig) << sig << ": " << st;
    EXPECT_EQ(temp_files_in(dir), 0) << sig;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.txt")) << sig;
  }
}
