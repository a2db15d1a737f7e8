// The URScript writer: the open-loop programs of sync=none byte for byte,
// and the step handshake of sync=io, read back from the programs and run
// on two simulated controllers of any speed.
#include "api/urscript_writer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

namespace reachgraph::api {
namespace {

using Json = nlohmann::json;

// Three steps: both arms act in the first (R2 after a delay), R1 sits out the
// split second, R2 the third; R1's removal has a transport and a release.
const Json& threeSteps() {
  static const Json document = Json::parse(R"json({
  "solved": true,
  "stats": {"paths": {"R1": {}, "R2": {}}},
  "sequence": [
    {"step": 1, "duration_s": 0.4,
     "R1": {"action": "remove", "object": "O3", "grasp": 2, "trajectory": {"segments": [
       {"kind": "approach", "points": [{"t": 0, "q": [0, 0]}, {"t": 0.16, "q": [0.5, -0.25]}]},
       {"kind": "grasp", "points": [{"t": 0.16, "q": [0.5, -0.25]}, {"t": 0.24, "q": [0.5, -0.25]}]},
       {"kind": "transport", "points": [{"t": 0.24, "q": [0.5, -0.25]}, {"t": 0.32, "q": [1, 0]}]},
       {"kind": "release", "points": [{"t": 0.32, "q": [1, 0]}, {"t": 0.36, "q": [1, 0]}]},
       {"kind": "retreat", "points": [{"t": 0.36, "q": [1, 0]}, {"t": 0.4, "q": [0, 0]}]}]}},
     "R2": {"action": "remove", "object": "O4", "grasp": 0, "trajectory": {"segments": [
       {"kind": "approach", "points": [{"t": 0.08, "q": [0, 0]}, {"t": 0.24, "q": [-0.5, 0.25]}]},
       {"kind": "grasp", "points": [{"t": 0.24, "q": [-0.5, 0.25]}, {"t": 0.32, "q": [-0.5, 0.25]}]},
       {"kind": "retreat", "points": [{"t": 0.32, "q": [-0.5, 0.25]}, {"t": 0.36, "q": [0, 0]}]}]}}},
    {"step": 2, "duration_s": 0.24, "split": true, "R1": null,
     "R2": {"action": "grasp", "object": "O1", "grasp": 5, "trajectory": {"segments": [
       {"kind": "approach", "points": [{"t": 0, "q": [0, 0]}, {"t": 0.16, "q": [0.25, 0.75]}]},
       {"kind": "grasp", "points": [{"t": 0.16, "q": [0.25, 0.75]}, {"t": 0.24, "q": [0.25, 0.75]}]}]}}},
    {"step": 3, "duration_s": 0.16,
     "R1": {"action": "grasp", "object": "O2", "grasp": 1, "trajectory": {"segments": [
       {"kind": "approach", "points": [{"t": 0, "q": [0, 0]}, {"t": 0.08, "q": [0.125, 0]}]},
       {"kind": "grasp", "points": [{"t": 0.08, "q": [0.125, 0]}, {"t": 0.16, "q": [0.125, 0]}]}]}}}
  ]
})json");
  return document;
}

// What the writer gave before the handshake existed, for threeSteps().
const char* const kOpenLoopR1 = R"(# reachgraph: R1's part of the plan, 3 steps, 0.800 s.
# Start it together with the other arm's program, both arms at home:
# the waits keep the two in step at every step boundary.
def reachgraph_R1():
  def reachgraph_grip():
    set_tool_digital_out(0, True)
  end
  def reachgraph_release():
    set_tool_digital_out(0, False)
  end
  # step 1: 0.4000 s
  # remove O3, grasp 2
  # approach
  servoj([0.500000, -0.250000], t=0.1600, lookahead_time=0.100, gain=300)
  # grasp
  reachgraph_grip()
  sleep(0.0800)
  # transport
  servoj([1.000000, 0.000000], t=0.0800, lookahead_time=0.100, gain=300)
  # release
  reachgraph_release()
  sleep(0.0400)
  # retreat
  servoj([0.000000, 0.000000], t=0.0400, lookahead_time=0.100, gain=300)
  # step 2: 0.2400 s (split: the arms run one after the other)
  # R1 waits
  sleep(0.2400)
  # step 3: 0.1600 s
  # grasp O2, grasp 1
  # approach
  servoj([0.125000, 0.000000], t=0.0800, lookahead_time=0.100, gain=300)
  # grasp
  reachgraph_grip()
  sleep(0.0800)
  stopj(2.0)
end
reachgraph_R1()
)";
const char* const kOpenLoopR2 = R"(# reachgraph: R2's part of the plan, 3 steps, 0.800 s.
# Start it together with the other arm's program, both arms at home:
# the waits keep the two in step at every step boundary.
def reachgraph_R2():
  def reachgraph_grip():
    set_tool_digital_out(0, True)
  end
  def reachgraph_release():
    set_tool_digital_out(0, False)
  end
  # step 1: 0.4000 s
  # remove O4, grasp 0
  # approach
  sleep(0.0800)  # the other arm goes first
  servoj([-0.500000, 0.250000], t=0.1600, lookahead_time=0.100, gain=300)
  # grasp
  reachgraph_grip()
  sleep(0.0800)
  # retreat
  servoj([0.000000, 0.000000], t=0.0400, lookahead_time=0.100, gain=300)
  sleep(0.0400)  # the step's end
  # step 2: 0.2400 s (split: the arms run one after the other)
  # grasp O1, grasp 5
  # approach
  servoj([0.250000, 0.750000], t=0.1600, lookahead_time=0.100, gain=300)
  # grasp
  reachgraph_grip()
  sleep(0.0800)
  # step 3: 0.1600 s
  # R2 waits
  sleep(0.1600)
  stopj(2.0)
end
reachgraph_R2()
)";

UrscriptOptions openLoop() {
  UrscriptOptions options;
  options.sync = UrscriptSync::kNone;
  return options;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// One top-level statement of a program's body that the handshake cares
// about: a step's start, time spent (servoj or sleep), a handshake, or the
// lines lowered at the end.
struct Event {
  enum Kind { kStep, kBusy, kHandshake, kLower } kind;
  int a = 0;  // the step; cycles; the phase shown
  int b = 0;  // the other phase accepted
};

std::vector<Event> events(const std::string& program) {
  static const std::regex step(R"(^  # step ([0-9]+):)"), sleep(R"(^  sleep\(([0-9.]+)\))"),
      servo(R"(^  servoj\(.*, t=([0-9.]+),)"),
      handshake(R"(^  reachgraph_handshake\((-?[0-9]+), (-?[0-9]+)\))");
  std::vector<Event> out;
  std::smatch match;
  auto cycles = [](const std::string& seconds) {
    return static_cast<int>(std::lround(std::stod(seconds) / 0.008));
  };
  for (const std::string& line : lines(program)) {
    if (std::regex_search(line, match, step))
      out.push_back({Event::kStep, std::stoi(match[1])});
    else if (std::regex_search(line, match, sleep) || std::regex_search(line, match, servo))
      out.push_back({Event::kBusy, cycles(match[1])});
    else if (std::regex_search(line, match, handshake))
      out.push_back({Event::kHandshake, std::stoi(match[1]), std::stoi(match[2])});
    else if (line.rfind("  reachgraph_show(-1)", 0) == 0)
      out.push_back({Event::kLower});
  }
  return out;
}

// The handshakes of a program in order, as "phase/or_phase", with "step N"
// where each step starts and "lower" where the lines go low.
std::vector<std::string> handshakeOutline(const std::string& program) {
  std::vector<std::string> out;
  for (const Event& e : events(program)) {
    if (e.kind == Event::kStep) out.push_back("step " + std::to_string(e.a));
    if (e.kind == Event::kHandshake) out.push_back(std::to_string(e.a) + "/" + std::to_string(e.b));
    if (e.kind == Event::kLower) out.push_back("lower");
  }
  return out;
}

// The writes reachgraph_show makes for each phase (0, 1, 2, and -1 for the
// last branch), as (line - first output, level), in the program's order.
using Writes = std::vector<std::pair<int, bool>>;
std::array<Writes, 4> showWrites(const std::string& program, int first_output) {
  static const std::regex branch(R"(^    (if|elif) phase == ([0-9]):|^    else:)"),
      write(R"(^      set_standard_digital_out\(([0-9]), (True|False)\))");
  std::array<Writes, 4> out;
  bool inside = false;
  int phase = -1;
  std::smatch match;
  for (const std::string& line : lines(program)) {
    if (line == "  def reachgraph_show(phase):") inside = true;
    if (!inside) continue;
    if (line == "  end") break;
    if (std::regex_search(line, match, branch))
      phase = match[2].matched ? std::stoi(match[2]) : 3;
    else if (std::regex_search(line, match, write))
      out.at(phase).emplace_back(std::stoi(match[1]) - first_output, match[2] == "True");
  }
  return out;
}

// Two controllers running their programs' handshakes over shared lines:
// each cycle each one runs one statement with its own probability (a slow
// controller, a late start), a write and a read of one line each take a
// statement, so the other sees every line change on its own; time spent is
// the program's cycles times a factor of the arm's (0: a step passed
// through at once). Checks, at each step's start, that the other arm has
// finished the step before and not started the next.
class TwoControllers {
 public:
  TwoControllers(const std::array<std::string, 2>& programs, std::mt19937& random)
      : random_(random) {
    for (int arm = 0; arm < 2; ++arm) {
      arms_[arm].events = events(programs[arm]);
      arms_[arm].show = showWrites(programs[arm], 0);
      arms_[arm].speed = std::uniform_real_distribution<double>(0.05, 1.0)(random_);
      arms_[arm].factor = std::uniform_int_distribution<int>(0, 2)(random_);
      arms_[arm].delay = std::uniform_int_distribution<int>(0, 300)(random_);
    }
  }

  // Runs both to their ends; false when they are stuck.
  bool run(long long max_cycles) {
    for (long long cycle = 0; cycle < max_cycles; ++cycle) {
      if (arms_[0].ended() && arms_[1].ended()) return true;
      for (int arm = 0; arm < 2; ++arm) {
        Arm& self = arms_[arm];
        if (self.delay > 0) {
          --self.delay;
          continue;
        }
        if (!self.ended() && std::bernoulli_distribution(self.speed)(random_)) statement(arm);
      }
    }
    return false;
  }

  int checkedStarts() const { return checked_starts_; }

 private:
  struct Arm {
    std::vector<Event> events;
    std::array<Writes, 4> show;
    double speed = 1;
    int factor = 1;
    int delay = 0;
    std::size_t at = 0;  // the event running
    int busy = -1;       // cycles left of a kBusy; -1: not begun
    Writes writes;       // what is left of a show
    bool shown = false, waiting = false;
    int reads = 0;  // 0, 1 or 2 lines read of the other's
    std::array<bool, 2> read{};
    std::array<bool, 2> lines{};    // this arm's outputs
    int started = 0, finished = 0;  // steps
    bool ended() const { return at == events.size(); }
  };

  static int phaseOf(const std::array<bool, 2>& read) {
    if (read[0] && !read[1]) return 0;
    if (read[0] && read[1]) return 1;
    if (read[1]) return 2;
    return -1;
  }

  void statement(int arm) {
    Arm& self = arms_[arm];
    Arm& other = arms_[1 - arm];
    const Event& e = self.events[self.at];
    switch (e.kind) {
      case Event::kStep:
        CHECK(other.finished >= e.a - 1);  // the other has finished the step before
        CHECK(other.started <= e.a);       // and has not started the next
        ++checked_starts_;
        self.started = e.a;
        ++self.at;
        return;
      case Event::kBusy:
        if (self.busy < 0) self.busy = e.a * self.factor;
        if (self.busy > 0 && --self.busy > 0) return;
        self.busy = -1;
        ++self.at;
        return;
      case Event::kLower:
      case Event::kHandshake: {
        if (!self.shown) {
          if (self.writes.empty() && !self.waiting) {
            self.finished = self.started;
            self.writes = self.show.at(e.kind == Event::kLower ? 3 : e.a);
            self.waiting = true;
          }
          if (!self.writes.empty()) {
            const auto [line, level] = self.writes.front();
            self.writes.erase(self.writes.begin());
            self.lines.at(line) = level;
            return;
          }
          self.shown = true;
        }
        if (e.kind == Event::kHandshake && self.reads < 2) {
          self.read.at(self.reads) = other.lines.at(self.reads);
          ++self.reads;
          return;
        }
        self.reads = 0;
        const int seen = phaseOf(self.read);
        if (e.kind == Event::kHandshake && seen != e.a && seen != e.b) return;  // sync()
        self.shown = self.waiting = false;
        ++self.at;
        return;
      }
    }
  }

  std::mt19937& random_;
  std::array<Arm, 2> arms_;
  int checked_starts_ = 0;
};

// `steps` steps, each with one arm acting or both or neither, some lasting
// no time at all.
Json manySteps(int steps, std::mt19937& random) {
  Json sequence = Json::array();
  for (int s = 1; s <= steps; ++s) {
    const int cycles = std::uniform_int_distribution<int>(0, 4)(random);
    const double duration = cycles * 0.008;
    Json step = {{"step", s}, {"duration_s", duration}};
    for (const char* robot : {"R1", "R2"}) {
      if (std::bernoulli_distribution(0.5)(random)) continue;
      const Json points = {{{"t", 0.0}, {"q", {0.0}}}, {{"t", duration}, {"q", {0.5}}}};
      step[robot] = {{"action", "remove"},
                     {"object", "O" + std::to_string(s)},
                     {"grasp", 0},
                     {"trajectory", {{"segments", {{{"kind", "approach"}, {"points", points}}}}}}};
    }
    sequence.push_back(step);
  }
  return {
      {"solved", true}, {"stats", {{"paths", {{"R1", {}}, {"R2", {}}}}}}, {"sequence", sequence}};
}

TEST_CASE("urscriptProgram with sync none is the open-loop program, byte for byte", "[urscript]") {
  CHECK(urscriptProgram(threeSteps(), "R1", openLoop()).value() == kOpenLoopR1);
  CHECK(urscriptProgram(threeSteps(), "R2", openLoop()).value() == kOpenLoopR2);
  CHECK_FALSE(urscriptProgram(threeSteps(), "R9", openLoop()));
}

TEST_CASE("A synced program shakes hands at its start and after every step, idle steps too",
          "[urscript]") {
  const std::string r1 = urscriptProgram(threeSteps(), "R1").value();
  const std::string r2 = urscriptProgram(threeSteps(), "R2").value();
  // Finished steps mod 3 shown, and the other's count accepted: the same or
  // the next, and at the end the other's lines low.
  const std::vector<std::string> outline = {"0/1", "step 1", "1/2",  "step 2",
                                            "2/0", "step 3", "0/-1", "lower"};
  CHECK(handshakeOutline(r1) == outline);  // R1 sits out step 2
  CHECK(handshakeOutline(r2) == outline);  // R2 sits out step 3
  CHECK_THAT(r1, Catch::Contains("  # R1 waits\n  sleep(0.2400)\n"
                                 "  reachgraph_handshake(2, 0)  # step 2 done: wait for R2 to "
                                 "finish it\n"));
  CHECK_THAT(r2, Catch::Contains("  # R2 waits\n  sleep(0.1600)\n  stopj(2.0)\n"
                                 "  reachgraph_handshake(0, -1)  # step 3 done: wait for R1 to "
                                 "finish it\n"));
  // The start waits before the first motion, the last handshake after the last.
  CHECK(r1.find("reachgraph_handshake(0, 1)  # wait for R2's program to start") <
        r1.find("servoj("));
  CHECK(r1.rfind("servoj(") < r1.find("reachgraph_handshake(0, -1)"));
  CHECK_THAT(r1, Catch::Contains("    a = get_standard_digital_in(0)\n"
                                 "    b = get_standard_digital_in(1)\n"));
  CHECK_THAT(r1, Catch::Contains("    while other != phase and other != or_phase:\n"
                                 "      sync()\n"));
  CHECK_THAT(r1, Catch::StartsWith("# reachgraph: R1's part of the plan, 3 steps, 0.800 s.\n"
                                   "# Start it and R2's program, both arms at home, in either "
                                   "order:\n"));
}

TEST_CASE("Both arms' synced programs agree on the handshake: one per boundary, the same phases",
          "[urscript]") {
  std::mt19937 random(17);
  for (int steps : {1, 2, 3, 4, 7}) {
    INFO(steps);
    const Json document = manySteps(steps, random);
    const auto r1 = handshakeOutline(urscriptProgram(document, "R1").value());
    const auto r2 = handshakeOutline(urscriptProgram(document, "R2").value());
    CHECK(r1 == r2);
    CHECK(std::count_if(r1.begin(), r1.end(), [](const std::string& s) {
            return s.find('/') != std::string::npos;
          }) == steps + 1);
  }
}

TEST_CASE("A synced program is the open-loop one with the handshake added, timing unchanged",
          "[urscript]") {
  for (const char* robot : {"R1", "R2"}) {
    INFO(robot);
    const auto synced = lines(urscriptProgram(threeSteps(), robot).value());
    const auto open = lines(urscriptProgram(threeSteps(), robot, openLoop()).value());
    // Every line of the open-loop body, from its def on, in the same order.
    auto from = std::find(open.begin(), open.end(), std::string("def reachgraph_") + robot + "():");
    REQUIRE(from != open.end());
    auto at = synced.begin();
    for (auto line = from; line != open.end(); ++line) {
      at = std::find(at, synced.end(), *line);
      CHECK(at != synced.end());
      if (at == synced.end()) break;
    }
  }
}

TEST_CASE("The handshake keeps two controllers a step apart at most, at any speeds, and ends",
          "[urscript]") {
  std::mt19937 random(2024);
  int starts = 0;
  for (int trial = 0; trial < 300; ++trial) {
    INFO("trial " << trial);
    const Json document = trial == 0 ? threeSteps() : manySteps(1 + trial % 9, random);
    TwoControllers dut(
        {urscriptProgram(document, "R1").value(), urscriptProgram(document, "R2").value()}, random);
    REQUIRE(dut.run(2'000'000));
    starts += dut.checkedStarts();
  }
  CHECK(starts > 1000);
}

TEST_CASE("The sync lines are the options' and are checked, ignored without sync", "[urscript]") {
  UrscriptOptions options;
  options.sync_output = 2;
  options.sync_input = 6;
  const std::string dut = urscriptProgram(threeSteps(), "R1", options).value();
  CHECK_THAT(dut, Catch::Contains("set_standard_digital_out(2, True)"));
  CHECK_THAT(dut, Catch::Contains("set_standard_digital_out(3, True)"));
  CHECK_THAT(dut, Catch::Contains("get_standard_digital_in(6)"));
  CHECK_THAT(dut, Catch::Contains("get_standard_digital_in(7)"));
  CHECK_THAT(dut, !Catch::Contains("set_standard_digital_out(0,"));
  CHECK_THAT(dut, !Catch::Contains("get_standard_digital_in(0)"));
  CHECK_THAT(dut, Catch::Contains("standard digital outputs 2 and 3"));

  for (int line : {-1, 7}) {
    INFO(line);
    UrscriptOptions bad;
    bad.sync_output = line;
    CHECK_THROWS_AS(urscriptProgram(threeSteps(), "R1", bad), std::invalid_argument);
    bad.sync_output = 0;
    bad.sync_input = line;
    CHECK_THROWS_AS(urscriptProgram(threeSteps(), "R1", bad), std::invalid_argument);
    bad.sync = UrscriptSync::kNone;
    CHECK(urscriptProgram(threeSteps(), "R1", bad).value() == kOpenLoopR1);
  }
}

TEST_CASE("A synced program of a plan with no steps has no handshake", "[urscript]") {
  const Json document = {{"solved", false},
                         {"stats", {{"paths", {{"R1", {}}, {"R2", {}}}}}},
                         {"sequence", Json::array()}};
  const std::string dut = urscriptProgram(document, "R1").value();
  CHECK_THAT(dut, Catch::Contains("# the plan is not solved: nothing to run\n  stopj(2.0)\nend\n"));
  CHECK_THAT(dut, !Catch::Contains("reachgraph_handshake"));
}

}  // namespace
}  // namespace reachgraph::api
