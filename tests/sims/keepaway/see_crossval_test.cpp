// Our see model against rcssserver's see messages (see_crossval.hpp): on made-up shows,
// where each rule can be broken on purpose, and on the slice of the restricted-vision
// reference in tests/data/keepaway-rcss-restricted (its README says where it comes from).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "sims/keepaway/perception.hpp"
#include "sims/keepaway/rcss_log.hpp"
#include "sims/keepaway/see_crossval.hpp"
#include "sims/keepaway/see_log.hpp"

namespace testbed::keepaway {
namespace {

namespace fs = std::filesystem;

const fs::path kSlice = fs::path(TESTBED_SOURCE_DIR) / "tests/data/keepaway-rcss-restricted";

VisionParams restricted() {
  VisionParams v;
  v.visible_angle = 90.0;
  return v;
}

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  std::ofstream(p) << text;
  return p;
}

// One keeper at the origin facing +x, its neck turned `neck` degrees, the ball and one
// taker where given; a second keeper far behind.
rcss::GameLog one_show(double neck, double bx, double by, double tx, double ty) {
  rcss::GameLog g;
  g.keepers = 2;
  g.takers = 1;
  rcss::Show s;
  s.time = 5;
  s.ball = {bx, by, 0, 0};
  rcss::LoggedPlayer me;
  me.neck_deg = neck;
  rcss::LoggedPlayer mate;
  mate.x = -15.0;
  rcss::LoggedPlayer taker;
  taker.x = tx;
  taker.y = ty;
  s.players = {me, mate, taker};
  g.shows.push_back(s);
  return g;
}

rcss::LoggedSee see_of(std::vector<rcss::LoggedSeenObject> objects) {
  rcss::LoggedSee s;
  s.keeper = true;
  s.unum = 1;
  s.time = 5;
  s.objects = std::move(objects);
  return s;
}

rcss::LoggedSeenObject ball(double dist, double dir, bool close = false) {
  rcss::LoggedSeenObject o;
  o.ball = true;
  o.close = close;
  o.has_dist = true;
  o.dist = dist;
  o.dir_deg = dir;
  return o;
}

rcss::LoggedSeenObject taker(double dist, double dir) {
  rcss::LoggedSeenObject o;
  o.team = 1;
  o.unum = 1;
  o.has_dist = true;
  o.dist = dist;
  o.dir_deg = dir;
  return o;
}

TEST(SeeLog, ReadsTheBallAndPlayersAndSkipsTheRest) {
  const fs::path p = write_temp(
      "see-log",
      "noise the player printed\n"
      "SEE keepers 2 (see 1374 ((f c) 10.8 -1 -0 0) ((b) 18.2 -1 0 -0) ((p \"keepers\" 1) "
      "14.9 39 -0 0 -55 -95) ((p \"takers\") 24.5 -3) ((P) 2.1 170) ((B) 1 -120) ((l t) 58 "
      "-46))\n"
      "SEE takers 1 (see 7)\n");
  const std::vector<rcss::LoggedSee> sees = rcss::read_see_log(p);
  fs::remove(p);
  ASSERT_EQ(sees.size(), 2u);
  EXPECT_TRUE(sees[0].keeper);
  EXPECT_EQ(sees[0].unum, 2);
  EXPECT_EQ(sees[0].time, 1374);
  ASSERT_EQ(sees[0].objects.size(), 5u);  // the flag and the line are skipped
  EXPECT_TRUE(sees[0].objects[0].ball);
  EXPECT_DOUBLE_EQ(sees[0].objects[0].dist, 18.2);
  EXPECT_EQ(sees[0].objects[1].team, 0);
  EXPECT_EQ(sees[0].objects[1].unum, 1);
  EXPECT_DOUBLE_EQ(sees[0].objects[1].dir_deg, 39);
  EXPECT_EQ(sees[0].objects[2].team, 1);
  EXPECT_EQ(sees[0].objects[2].unum, 0);
  EXPECT_TRUE(sees[0].objects[3].close);
  EXPECT_FALSE(sees[0].objects[3].ball);
  EXPECT_TRUE(sees[0].objects[4].close && sees[0].objects[4].ball);
  EXPECT_FALSE(sees[1].keeper);
  EXPECT_TRUE(sees[1].objects.empty());
}

TEST(SeeLog, AMalformedLineNamesTheFileAndLine) {
  const fs::path p = write_temp("see-log-bad", "SEE keepers 1 (see 3 ((p \"goalies\" 1) 3 4))\n");
  try {
    rcss::read_see_log(p);
    ADD_FAILURE() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ":1: team 'goalies'"), std::string::npos)
        << e.what();
  }
  fs::remove(p);
}

TEST(SeeCheck, AgreesWithWhatTheServerWouldSend) {
  // Ball 5 m ahead and 1 m left: 5.099 m, 11.31 degrees; the taker 2 m behind: close.
  const rcss::GameLog g = one_show(0.0, 5.0, 1.0, -2.0, 0.0);
  const double d = quantise_distance(std::hypot(5.0, 1.0));
  rcss::LoggedSeenObject close_taker;
  close_taker.close = true;
  close_taker.has_dist = true;
  close_taker.dist = 2.0;
  close_taker.dir_deg = 180;
  const SeeCheck ok = check_sees(g, {see_of({ball(d, 11), close_taker})}, restricted());
  EXPECT_EQ(ok.messages, 1);
  EXPECT_EQ(ok.violations(), 0) << (ok.examples.empty() ? "" : ok.examples[0]);
  EXPECT_EQ(ok.objects, 2);
  // A direction a degree off, a distance a step off, each found.
  EXPECT_EQ(check_sees(g, {see_of({ball(d, 12), close_taker})}, restricted()).direction_violations,
            1);
  EXPECT_EQ(check_sees(g, {see_of({ball(d + 0.1, 11), close_taker})}, restricted())
                .distance_violations,
            1);
  // Leaving out the close taker, or sending it as seen in the cone, breaks the set.
  EXPECT_EQ(check_sees(g, {see_of({ball(d, 11)})}, restricted()).set_violations, 1);
  EXPECT_EQ(check_sees(g, {see_of({ball(d, 11), taker(2.0, 180)})}, restricted()).set_violations,
            1);
}

TEST(SeeCheck, TheConeFollowsTheNeck) {
  // The ball 60 degrees left: outside a 90-degree cone facing ahead, inside it with the
  // neck turned 30 degrees left (sent at 30 degrees from the head).
  const double x = 10.0 * std::cos(60.0 * M_PI / 180.0), y = 10.0 * std::sin(60.0 * M_PI / 180.0);
  const rcss::GameLog ahead = one_show(0.0, x, y, 30.0, 0.0);
  const rcss::GameLog turned = one_show(30.0, x, y, 30.0, 0.0);
  const double d = quantise_distance(10.0);
  // Ahead: the taker 30 m straight on is in the cone (beyond 20 m it may come unnumbered).
  const double dt = quantise_distance(30.0);
  EXPECT_EQ(check_sees(ahead, {see_of({taker(dt, 0)})}, restricted()).violations(), 0);
  EXPECT_EQ(check_sees(ahead, {see_of({ball(d, 60), taker(dt, 0)})}, restricted()).set_violations,
            1);
  // Turned: the ball at 30 degrees, the taker at -30.
  EXPECT_EQ(check_sees(turned, {see_of({ball(d, 30), taker(dt, -30)})}, restricted()).violations(),
            0);
  // At 360 degrees everything is in view: leaving the ball out is an error.
  EXPECT_EQ(check_sees(ahead, {see_of({taker(dt, 0)})}, VisionParams{}).set_violations, 1);
}

TEST(SeeCheck, TimingIsTwoCyclesOfThree) {
  const rcss::GameLog g = one_show(0.0, 50.0, 0.0, 50.0, 5.0);  // nothing in view
  std::vector<rcss::LoggedSee> sees;
  for (long t = 1; t <= 30; ++t) {
    if (t % 3 == 2) continue;
    rcss::LoggedSee s = see_of({});
    s.time = t;
    sees.push_back(s);
  }
  EXPECT_EQ(check_sees(g, sees, restricted()).timing_violations, 0);
  sees.erase(sees.begin() + 5);  // one missing
  EXPECT_EQ(check_sees(g, sees, restricted()).timing_violations, 1);
}

TEST(SeeCheck, TheReferenceSliceAgreesMessageByMessage) {
  for (const char* run : {"see-hold-20", "see-rand-20", "see-hand-20"}) {
    const rcss::ReferenceRun ref = rcss::read_reference_run(kSlice / run, false);
    const std::vector<rcss::LoggedSee> sees =
        rcss::read_see_log(rcss::find_log(kSlice / run, "see.log", true));
    const SeeCheck r = check_sees(ref.game, sees, restricted());
    EXPECT_GT(r.messages, 3000) << run;
    EXPECT_GT(r.distances, 8000) << run;
    EXPECT_EQ(r.violations(), 0) << run << ": " << (r.examples.empty() ? "" : r.examples[0]);
    // The log's rounding leaves at most a handful in a thousand open.
    EXPECT_LT(static_cast<double>(r.ambiguous), 1e-3 * static_cast<double>(r.objects)) << run;
    // A cone 10 degrees narrower than the server's, or sees without the neck, disagree.
    VisionParams narrower = restricted();
    narrower.visible_angle = 80.0;
    EXPECT_GT(check_sees(ref.game, sees, narrower).set_violations, 100) << run;
    rcss::GameLog no_necks = ref.game;
    for (rcss::Show& s : no_necks.shows)
      for (rcss::LoggedPlayer& p : s.players) p.neck_deg = 0.0;
    EXPECT_GT(check_sees(no_necks, sees, restricted()).set_violations, 100) << run;
  }
}

}  // namespace
}  // namespace testbed::keepaway
