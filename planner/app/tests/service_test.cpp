#include "planner/app/service.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <orchard_lcm/channels.hpp>
#include <thread>

#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "planner/core/synthetic_vineyard.hpp"
#include "tests/support/test_key.hpp"

namespace orchard::planner::app {
namespace {

using lcm_adapt::to_message;

orchard::plan_request_t coverage_request(int64_t id) {
  orchard::plan_request_t r{};
  r.request_id = id;
  r.mode = orchard::plan_request_t::MODE_COVERAGE;
  r.start_x_m = 1.5;
  r.start_y_m = 1.5;
  r.first_lane = -1;
  r.last_lane = -1;
  r.smooth = true;
  return r;
}

TEST(PlannerService, NoMapThenMapThenPlan) {
  const auto v = make_paper_30x30_vineyard();
  PlannerService s(AppConfig{}, v.rows);
  auto reply = s.on_request(coverage_request(1), 10);
  EXPECT_FALSE(reply.status.success);
  EXPECT_FALSE(reply.status.have_map);
  EXPECT_FALSE(reply.path);
  ASSERT_FALSE(s.on_grid(to_message(v.grid, 5)));
  reply = s.on_request(coverage_request(2), 11);
  ASSERT_TRUE(reply.status.success) << reply.status.message;
  ASSERT_TRUE(reply.path);
  EXPECT_EQ(reply.status.request_id, 2);
  EXPECT_EQ(reply.status.lanes_covered, 10);
  EXPECT_GT(reply.path->size(), 1000u);
  const auto msg = lcm_adapt::to_message(*reply.path, reply.status.path_id, 0);
  EXPECT_TRUE(lcm_adapt::to_core(msg, lcm_adapt::Limits{})) << lcm_adapt::to_core(msg, {}).error;
  ASSERT_TRUE(s.latest_path());
  EXPECT_EQ(s.latest_path_id(), reply.status.path_id);
  EXPECT_EQ(reply.status.lanes_requested, 10);
  EXPECT_EQ(reply.status.num_skipped, 0);
  EXPECT_EQ(reply.status.turn_summary, "9 u_turn");
  // A client that re-sends the request (it had not heard the answer) gets the same path, not
  // a second one that would replace the first while the robot follows it.
  const auto again = s.on_request(coverage_request(2), 12);
  EXPECT_EQ(again.status.path_id, reply.status.path_id);
  EXPECT_EQ(again.status.utime, 12);
  ASSERT_TRUE(again.path);
  EXPECT_EQ(again.path->size(), reply.path->size());
  EXPECT_NE(s.on_request(coverage_request(3), 13).status.path_id, reply.status.path_id);
}

TEST(PlannerService, BadRequestsAndMessagesAreReportedNotFatal) {
  const auto v = make_paper_30x30_vineyard();
  PlannerService s(AppConfig{}, {});  // rows detected from the map
  ASSERT_FALSE(s.set_map(v.grid));
  EXPECT_NE(s.field_report().find("detected 9 rows"), std::string::npos) << s.field_report();
  auto req = coverage_request(3);
  req.start_x_m = 3.5;  // inside a row
  req.start_y_m = 10.5;
  auto reply = s.on_request(req, 0);
  EXPECT_FALSE(reply.status.success) << reply.status.message;
  EXPECT_NE(reply.status.message.find("obstacle"), std::string::npos);
  req.mode = 7;
  EXPECT_NE(s.on_request(req, 0).status.message.find("mode"), std::string::npos);
  orchard::grid_map_t bad = to_message(v.grid, 0);
  bad.cells.pop_back();
  EXPECT_TRUE(s.on_grid(bad));
  EXPECT_EQ(s.rejected_messages(), 1u);
  // Hostile bytes: a grid whose frame string claims length 0 is refused and counted.
  auto bytes = std::vector<unsigned char>(static_cast<std::size_t>(to_message(v.grid, 0).getEncodedSize()));
  to_message(v.grid, 0).encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  bytes[16] = bytes[17] = bytes[18] = bytes[19] = 0;
  EXPECT_TRUE(s.on_grid_bytes(bytes.data(), bytes.size(), "GRID_MAP"));
  EXPECT_EQ(s.rejects().on("GRID_MAP"), 2);
  EXPECT_TRUE(s.have_map());  // the old map stays
  req = coverage_request(4);
  req.mode = orchard::plan_request_t::MODE_GOAL;
  req.goal_x_m = 29.0;
  req.goal_y_m = 28.0;
  req.goal_yaw_rad = 0.0;
  reply = s.on_request(req, 0);
  EXPECT_TRUE(reply.status.success) << reply.status.message;
}

// Signed end to end: GRID_MAP and PLAN_REQUEST verified, every chunk (re-publications too)
// signed as the planner's link with a fresh timestamp; an unsigned request gets a refusal.
TEST(PlannerService, OverLcmRequestGivesPathAndStatusAndRepublishes) {
  const std::string url = "udpm://239.255.76.67:7791?ttl=0";
  const test_support::TestDir dir;
  test_support::TestKey key(dir);
  const auto v = make_paper_30x30_vineyard();
  PlannerService service(AppConfig{}, v.rows);
  std::atomic<bool> stop{false};
  ServiceSecurity security;
  security.key = key.key();
  std::thread server([&] { run_service(service, url, 0.3, stop, false, security); });
  lcm::LCM client(url);
  ASSERT_TRUE(client.good());
  struct Sink {
    int paths = 0, statuses = 0, unverified_chunks = 0;
    orchard::planner_status_t last;
    lcm_adapt::PathAssembler assembler{{}};
    lcm_adapt::Verifier* verifier = nullptr;
    void path(const lcm::ReceiveBuffer* rb, const std::string& channel) {
      auto c = lcm_adapt::decode_path_chunk(rb->data, rb->data_size, {});
      if (!c) return;
      const auto sig = verifier->verify(channel, *c.value, lcm_adapt::signing_now_10us());
      if (!sig.ok() || c.value->sig.link_id != lcm_adapt::kLinkPlanner) {
        ++unverified_chunks;
        return;
      }
      const auto r = assembler.add(*c.value, 0);
      if (r.outcome == lcm_adapt::PathAssembler::Outcome::kCompleted ||
          (r.outcome == lcm_adapt::PathAssembler::Outcome::kDuplicate && c.value->chunk_index == 0)) {
        ++paths;  // a whole path, or the start of its re-publication
      }
    }
    void status(const lcm::ReceiveBuffer*, const std::string&, const orchard::planner_status_t* m) {
      ++statuses;
      last = *m;
    }
  } sink;
  lcm_adapt::Verifier chunk_verifier(key.key(), {});
  sink.verifier = &chunk_verifier;
  client.subscribe(orchard::channels::kPathChunk, &Sink::path, &sink);
  client.subscribe(orchard::channels::kPlannerStatus, &Sink::status, &sink);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // The map as signed GRID_CHUNKs, as orchard-mapper online publishes it (the service has none).
  lcm_adapt::GridSender grid_sender(client, {.chunk_cells = 100}, &key.signer());
  grid_sender.send(v.grid, 1);
  EXPECT_GT(grid_sender.chunk_count(), 2u);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const orchard::plan_request_t stranger = coverage_request(76);  // unsigned
  client.publish(orchard::channels::kPlanRequest, &stranger);
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (sink.statuses == 0 && std::chrono::steady_clock::now() < deadline) client.handleTimeout(100);
  ASSERT_EQ(sink.statuses, 1);
  EXPECT_FALSE(sink.last.success);
  EXPECT_EQ(sink.last.request_id, 76);
  EXPECT_EQ(sink.last.message, "PLAN_REQUEST refused: unsigned");
  EXPECT_EQ(sink.last.last_reject, "PLAN_REQUEST: unsigned");
  EXPECT_TRUE(sink.last.have_map);  // the signed GRID_MAP was taken
  const orchard::plan_request_t req = key.sign(orchard::channels::kPlanRequest, coverage_request(77));
  client.publish(orchard::channels::kPlanRequest, &req);
  deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while ((sink.statuses < 2 || sink.paths < 2) && std::chrono::steady_clock::now() < deadline) client.handleTimeout(100);
  client.publish(orchard::channels::kPlanRequest, &req);  // replayed: refused, not re-planned
  deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (sink.statuses < 3 && std::chrono::steady_clock::now() < deadline) client.handleTimeout(100);
  stop = true;
  server.join();
  ASSERT_EQ(sink.statuses, 3);
  EXPECT_NE(sink.last.message.find("replayed"), std::string::npos) << sink.last.message;
  EXPECT_EQ(sink.unverified_chunks, 0);
  EXPECT_GE(sink.paths, 2);  // the reply and at least one re-publication, each verified
  EXPECT_EQ(service.latest_path_id(), 1);
}

// Without a key the service refuses GRID_MAP (and so never plans), saying why.
TEST(PlannerService, WithoutAKeyGridMapIsRefused) {
  const auto v = make_paper_30x30_vineyard();
  PlannerService s(AppConfig{}, v.rows);
  ServiceSecurity none;
  none.key_error = "key file /etc/orchard/lcm.key: No such file or directory";
  s.set_security(none);
  orchard::grid_map_t grid = to_message(v.grid, 1);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(grid.getEncodedSize()));
  grid.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  const auto err = s.on_grid_bytes(bytes.data(), bytes.size(), orchard::channels::kGridMap);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("no key: key file /etc/orchard/lcm.key"), std::string::npos) << *err;
  EXPECT_FALSE(s.have_map());
  EXPECT_EQ(s.rejects().on(orchard::channels::kGridMap), 1);
}

}  // namespace
}  // namespace orchard::planner::app
