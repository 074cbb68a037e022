#include "common/map_server_io.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/test_dir.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace orchard::common {
namespace {

namespace fs = std::filesystem;

class MapServerIo : public ::testing::Test {
 protected:
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
  }
  static std::string error_of(const std::string& yaml) {
    return test_support::error_of<MapIoError>([&] { read_map_server(yaml); });
  }
  const test_support::TestDir test_dir_;  ///< this test's own folder (tests run in parallel)
  const fs::path dir_ = test_dir_.path();
};

OccupancyGrid random_trinary(int w, int h, unsigned seed) {
  OccupancyGrid g(w, h, 0.1, -3.5, 12.25);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 2);
  for (auto& c : g.cells) c = d(rng) == 0 ? -1 : d(rng) == 1 ? 100 : 0;
  return g;
}

// The probe: a PGM header claiming 30000x30000 on a few bytes made the planner allocate
// 3.6 GB before checking the data length. Under a 512 MB address-space limit (a forked child, so
// the limit does not touch other tests) the reader must refuse it with the byte count, not
// throw bad_alloc.
TEST_F(MapServerIo, AHugeHeaderOnLittleDataIsRefusedBeforeAllocating) {
  const std::string yaml = "image: huge.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  write("huge.yaml", yaml);
  write("ascii.yaml", "image: ascii.pgm\n" + yaml.substr(yaml.find('\n') + 1));
  write("huge.pgm", "P5\n30000 30000\n255\n" + std::string(64, '\x7f'));
  write("ascii.pgm", "P2\n30000 30000\n255\n0 0 0 0\n");
  for (const char* name : {"huge.yaml", "ascii.yaml"}) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const rlimit limit{512u << 20, 512u << 20};
      setrlimit(RLIMIT_AS, &limit);
      try {
        read_map_server(file(name));
      } catch (const MapIoError& e) {
        _exit(std::string(e.what()).find("truncated pixel data") != std::string::npos ? 0 : 2);
      } catch (const std::bad_alloc&) {
        _exit(3);
      }
      _exit(4);
    }
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << name;
    EXPECT_EQ(WEXITSTATUS(status), 0) << name << ": 2 other error, 3 bad_alloc, 4 accepted";
  }
  const std::string what = error_of(file("huge.yaml"));
  EXPECT_NE(what.find("huge.pgm: byte 19"), std::string::npos) << what;
  EXPECT_NE(what.find("64 bytes for the 30000x30000 pixels"), std::string::npos) << what;
}

TEST_F(MapServerIo, RoundTripBinaryAndAscii) {
  const OccupancyGrid g = random_trinary(37, 21, 7);
  for (bool binary : {true, false}) {
    MapWriteOptions o;
    o.binary = binary;
    write_map_server(file("m.yaml"), g, o);
    EXPECT_FALSE(fs::exists(file("m.yaml.tmp")));
    const OccupancyGrid r = read_map_server(file("m.yaml"));
    EXPECT_EQ(r.width, g.width);
    EXPECT_EQ(r.height, g.height);
    EXPECT_DOUBLE_EQ(r.resolution_m, g.resolution_m);
    EXPECT_DOUBLE_EQ(r.origin_x_m, g.origin_x_m);
    EXPECT_DOUBLE_EQ(r.origin_y_m, g.origin_y_m);
    EXPECT_EQ(r.cells, g.cells);
  }
}

TEST_F(MapServerIo, DatumRoundTripsAndOlderFilesHaveNone) {
  OccupancyGrid g = random_trinary(5, 4, 3);
  g.datum = Datum{-33.868812345678, 151.209298765432, 42.125};
  write_map_server(file("d.yaml"), g);
  const OccupancyGrid r = read_map_server(file("d.yaml"));
  ASSERT_TRUE(r.datum.has_value());
  EXPECT_DOUBLE_EQ(r.datum->latitude_deg, g.datum->latitude_deg);
  EXPECT_DOUBLE_EQ(r.datum->longitude_deg, g.datum->longitude_deg);
  EXPECT_DOUBLE_EQ(r.datum->height_m, g.datum->height_m);
  // Independent reader: plain yaml-cpp sees the three keys where map_server ignores them.
  const YAML::Node y = YAML::LoadFile(file("d.yaml"));
  EXPECT_DOUBLE_EQ(y["datum"]["latitude_deg"].as<double>(), g.datum->latitude_deg);
  EXPECT_DOUBLE_EQ(y["datum"]["height_m"].as<double>(), 42.125);
  EXPECT_EQ(y["image"].as<std::string>(), "d.pgm");

  g.datum.reset();
  write_map_server(file("n.yaml"), g);
  EXPECT_FALSE(read_map_server(file("n.yaml")).datum.has_value());
  EXPECT_FALSE(YAML::LoadFile(file("n.yaml"))["datum"]);

  // A datum that lacks a key is an error naming it.
  write("p.yaml", "image: d.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n"
                  "free_thresh: 0.196\ndatum: {latitude_deg: 37.0, longitude_deg: 117.0}\n");
  EXPECT_NE(error_of(file("p.yaml")).find("datum.height_m"), std::string::npos);
}

TEST_F(MapServerIo, ScaleModeKeepsIntermediateOccupancy) {
  OccupancyGrid g(101, 1, 0.05, 0, 0);
  for (int i = 0; i <= 100; ++i) g.at(i, 0) = static_cast<int8_t>(i);
  MapWriteOptions o;
  o.mode = MapMode::kScale;
  write_map_server(file("s.yaml"), g, o);
  const OccupancyGrid r = read_map_server(file("s.yaml"));
  for (int i = 0; i <= 100; ++i) EXPECT_NEAR(r.at(i, 0), i, 2) << i;
}

TEST_F(MapServerIo, ReadsHandWrittenMapServerFile) {
  // 3x2 image, top row first: map_saver values 0 (occupied), 205 (unknown), 254 (free).
  write("a.pgm", "P2\n# comment\n3 2\n255\n0 205 254\n254 254 0\n");
  write("a.yaml",
        "image: a.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid g = read_map_server(file("a.yaml"));
  ASSERT_EQ(g.width, 3);
  ASSERT_EQ(g.height, 2);
  // The image's top row is y = 1 (the larger y).
  EXPECT_EQ(g.at(0, 1), 100);
  EXPECT_EQ(g.at(1, 1), -1);
  EXPECT_EQ(g.at(2, 1), 0);
  EXPECT_EQ(g.at(0, 0), 0);
  EXPECT_EQ(g.at(2, 0), 100);
  EXPECT_EQ(*g.world_to_cell(1.1, 2.1), Eigen::Vector2i(0, 0));
  // negate flips the meaning of white and black.
  write("b.yaml",
        "image: a.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 1\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid n = read_map_server(file("b.yaml"));
  EXPECT_EQ(n.at(0, 1), 0);
  EXPECT_EQ(n.at(2, 1), 100);
}

TEST_F(MapServerIo, MissingKeyNamesFileKeyAndLine) {
  write("a.pgm", "P2 1 1 255 0\n");
  write("m.yaml", "image: a.pgm\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  const std::string e = error_of(file("m.yaml"));
  EXPECT_NE(e.find("m.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("resolution"), std::string::npos) << e;
  write("t.yaml", "image: a.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
                  "occupied_thresh: 0.1\nfree_thresh: 0.2\n");
  const std::string t = error_of(file("t.yaml"));
  EXPECT_NE(t.find("t.yaml:5"), std::string::npos) << t;
  EXPECT_NE(t.find("free_thresh"), std::string::npos) << t;
  write("o.yaml", "image: a.pgm\nresolution: 0.1\norigin: [0, 0]\n"
                  "occupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_NE(error_of(file("o.yaml")).find("origin"), std::string::npos);
}

TEST_F(MapServerIo, CorruptPgmNamesByte) {
  const std::string yaml =
      "image: c.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n";
  write("c.yaml", yaml);
  write("c.pgm", std::string("P5\n4 4\n255\n") + std::string(10, '\xfe'));  // 16 needed
  std::string e = error_of(file("c.yaml"));
  EXPECT_NE(e.find("c.pgm"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  EXPECT_NE(e.find("byte 11"), std::string::npos) << e;
  write("c.pgm", "P6\n1 1\n255\n...");
  EXPECT_NE(error_of(file("c.yaml")).find("magic"), std::string::npos);
  write("c.pgm", "P2\n2 1\n255\n0 x\n");
  e = error_of(file("c.yaml"));
  EXPECT_NE(e.find("line 4"), std::string::npos) << e;
  write("c.pgm", "P2\n2 1\n100\n0 200\n");
  EXPECT_NE(error_of(file("c.yaml")).find("larger than 100"), std::string::npos);
  fs::remove(file("c.pgm"));
  EXPECT_NE(error_of(file("c.yaml")).find("cannot open"), std::string::npos);
}

TEST_F(MapServerIo, SixteenBitPgm) {
  write("w.pgm", std::string("P5 2 1 65535\n") + std::string("\x00\x00\xff\xff", 4));
  write("w.yaml", "image: w.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
                  "occupied_thresh: 0.65\nfree_thresh: 0.2\n");
  const OccupancyGrid g = read_map_server(file("w.yaml"));
  EXPECT_EQ(g.at(0, 0), 100);
  EXPECT_EQ(g.at(1, 0), 0);
}

TEST_F(MapServerIo, WriteRejectsInvalidGridWithoutLeavingFiles) {
  OccupancyGrid g(3, 3, 0.1, 0, 0);
  g.cells.resize(4);
  EXPECT_THROW(write_map_server(file("bad.yaml"), g), std::invalid_argument);
  EXPECT_FALSE(fs::exists(file("bad.yaml")));
  EXPECT_FALSE(fs::exists(file("bad.pgm")));
}

}  // namespace
}  // namespace orchard::common
