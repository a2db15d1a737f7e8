#include "api/urscript_writer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace reachgraph::api {

namespace {

std::string number(double value, int decimals) {
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;  // never "-0.000"
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// Times in whole 0.1 ms: every wait and servo time is a difference of
// these, so they add up exactly to each step's length on both arms.
constexpr double kTicksPerSecond = 1e4;
long long ticks(double seconds) {
  return std::llround(seconds * kTicksPerSecond);
}
std::string seconds(long long ticks) {
  return number(static_cast<double>(ticks) / kTicksPerSecond, 4);
}

std::string joints(const nlohmann::json& q) {
  std::string out = "[";
  for (std::size_t j = 0; j < q.size(); ++j) out += (j ? ", " : "") + number(q[j].get<double>(), 6);
  return out + "]";
}

// URScript identifiers: letters, digits and underscores.
std::string identifier(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return out;
}

// The handshake of docs/urscript-sync.md. An arm shows how many steps it
// has finished, mod 3, on two outputs, and before each step waits until the
// other arm shows the same count or the next one (it has finished this step
// and the next, and waits there). Three values tell the count behind from
// the one ahead: with a parity bit, an arm that saw the other's bit match
// and went on through a short step would flip its bit back before a slower
// controller had read it, and both would wait for ever. From one count to
// the next one line changes (2 to 0 passes through both low), and both
// lines are low while no program runs, which reads as wait.
void writeHandshakeFunctions(std::ostream& out, const UrscriptOptions& options,
                             const std::string& other) {
  const std::string out_a = std::to_string(options.sync_output);
  const std::string out_b = std::to_string(options.sync_output + 1);
  const std::string in_a = std::to_string(options.sync_input);
  const std::string in_b = std::to_string(options.sync_input + 1);
  auto set = [&](const std::string& line, bool high) {
    out << "      set_standard_digital_out(" << line << ", " << (high ? "True" : "False") << ")\n";
  };
  out << "  # The step handshake with " << other << " (docs/urscript-sync.md): the steps\n"
      << "  # this arm has finished, mod 3, on standard digital outputs " << out_a << " and "
      << out_b << ",\n"
      << "  # " << other << "'s on standard digital inputs " << in_a << " and " << in_b
      << "; both low: no program runs.\n"
      << "  def reachgraph_show(phase):\n"
      << "    if phase == 0:\n";
  set(out_b, false);
  set(out_a, true);
  out << "    elif phase == 1:\n";
  set(out_a, true);
  set(out_b, true);
  out << "    elif phase == 2:\n";
  set(out_b, true);
  set(out_a, false);
  out << "    else:\n";
  set(out_a, false);
  set(out_b, false);
  out << "    end\n"
      << "  end\n"
      << "  def reachgraph_other():\n"
      << "    a = get_standard_digital_in(" << in_a << ")\n"
      << "    b = get_standard_digital_in(" << in_b << ")\n"
      << "    if a and not b:\n"
      << "      return 0\n"
      << "    elif a and b:\n"
      << "      return 1\n"
      << "    elif b:\n"
      << "      return 2\n"
      << "    end\n"
      << "    return -1\n"
      << "  end\n"
      << "  # Shows this arm's count, then waits until " << other << " shows it or or_phase.\n"
      << "  def reachgraph_handshake(phase, or_phase):\n"
      << "    reachgraph_show(phase)\n"
      << "    other = reachgraph_other()\n"
      << "    while other != phase and other != or_phase:\n"
      << "      sync()\n"
      << "      other = reachgraph_other()\n"
      << "    end\n"
      << "  end\n";
}

// After `finished` of `steps` steps (0: the start). After the last one the
// other arm may have gone on to lower its lines, which reads -1; nothing
// moves after it.
void writeBoundary(std::ostream& out, int finished, int steps, const std::string& other) {
  const bool last = finished == steps;
  out << "  reachgraph_handshake(" << finished % 3 << ", " << (last ? -1 : (finished + 1) % 3)
      << ")  # ";
  if (finished == 0)
    out << "wait for " << other << "'s program to start\n";
  else
    out << "step " << finished << " done: wait for " << other << " to finish it\n";
  if (last) out << "  reachgraph_show(-1)  # both lines low: the next run starts clean\n";
}

void writeAction(std::ostream& out, const nlohmann::json& action, long long duration,
                 const std::string& servo_tail) {
  out << "  # " << action.at("action").get<std::string>() << " "
      << action.at("object").get<std::string>() << ", grasp " << action.at("grasp").get<int>()
      << "\n";
  long long now = 0;
  bool first = true;
  for (const auto& segment : action.at("trajectory").at("segments")) {
    const std::string kind = segment.at("kind");
    out << "  # " << kind << "\n";
    const auto& points = segment.at("points");
    for (std::size_t i = 0; i < points.size(); ++i) {
      const long long at = ticks(points[i].at("t").get<double>());
      const auto& q = points[i].at("q");
      if (first) {
        if (at > 0) out << "  sleep(" << seconds(at) << ")  # the other arm goes first\n";
        first = false;
      } else if (at > now) {
        const bool still = i > 0 && q == points[i - 1].at("q");
        if (still && kind == "grasp") out << "  reachgraph_grip()\n";
        if (still && kind == "release") out << "  reachgraph_release()\n";
        if (still)
          out << "  sleep(" << seconds(at - now) << ")\n";
        else
          out << "  servoj(" << joints(q) << ", t=" << seconds(at - now) << servo_tail;
      }
      now = std::max(now, at);
    }
  }
  if (duration > now) out << "  sleep(" << seconds(duration - now) << ")  # the step's end\n";
}

}  // namespace

std::optional<std::string> urscriptProgram(const nlohmann::json& result, const std::string& robot,
                                           const UrscriptOptions& options) {
  const bool synced = options.sync == UrscriptSync::kIo;
  for (const int line : {options.sync_output, options.sync_input}) {
    if (synced && (line < 0 || line > kUrscriptLastSyncLine)) {
      throw std::invalid_argument("urscriptProgram: a sync line must be 0-" +
                                  std::to_string(kUrscriptLastSyncLine) + ", not " +
                                  std::to_string(line));
    }
  }
  const auto& paths = result.at("stats").at("paths");
  if (!paths.contains(robot)) return std::nullopt;
  if (const auto robots = result.find("robots"); robots != result.end() &&
                                                 robots->contains(robot) &&
                                                 !robots->at(robot).value("universal_robot", true))
    throw NotAUniversalRobot("robot '" + robot +
                             "' is not a UR arm (its chain is not the UR joint layout): its "
                             "controller runs no URScript; use the result's trajectories");
  std::string other = "the other arm";
  if (paths.size() == 2) {
    for (const auto& entry : paths.items())
      if (entry.key() != robot) other = entry.key();
  }
  const auto& sequence = result.at("sequence");
  const int steps = static_cast<int>(sequence.size());
  double total = 0.0;
  for (const auto& step : sequence) total += step.value("duration_s", 0.0);

  std::ostringstream out;
  const std::string name = "reachgraph_" + identifier(robot);
  out << "# reachgraph: " << robot << "'s part of the plan, " << sequence.size() << " steps, "
      << number(total, 3) << " s.\n";
  if (synced) {
    out << "# Start it and " << other << "'s program, both arms at home, in either order:\n"
        << "# each step starts when both arms have finished the one before (a handshake\n"
        << "# on standard digital I/O wired between the controllers: docs/urscript-sync.md).\n";
  } else {
    out << "# Start it together with the other arm's program, both arms at home:\n"
        << "# the waits keep the two in step at every step boundary.\n";
  }
  out << "def " << name << "():\n"
      << "  def reachgraph_grip():\n    " << options.grip << "\n  end\n"
      << "  def reachgraph_release():\n    " << options.release << "\n  end\n";
  if (synced && steps > 0) writeHandshakeFunctions(out, options, other);
  if (sequence.empty()) {
    out << "  # the plan is not solved: nothing to run\n";
  } else if (!result.value("solved", false)) {
    out << "  # a partial plan: the targets its result lists as unsolved are not reached\n";
  }
  if (synced && steps > 0) writeBoundary(out, 0, steps, other);
  const std::string servo_tail = ", lookahead_time=" + number(options.lookahead_time, 3) +
                                 ", gain=" + number(options.gain, 0) + ")\n";
  for (int s = 0; s < steps; ++s) {
    const auto& step = sequence[s];
    const long long duration = ticks(step.value("duration_s", 0.0));
    out << "  # step " << step.at("step").get<int>() << ": " << seconds(duration) << " s"
        << (step.value("split", false) ? " (split: the arms run one after the other)" : "") << "\n";
    const auto found = step.find(robot);
    if (found == step.end() || found->is_null())
      out << "  # " << robot << " waits\n  sleep(" << seconds(duration) << ")\n";
    else
      writeAction(out, *found, duration, servo_tail);
    if (synced && s + 1 < steps) writeBoundary(out, s + 1, steps, other);
  }
  out << "  stopj(2.0)\n";
  if (synced && steps > 0) writeBoundary(out, steps, steps, other);
  out << "end\n" << name << "()\n";
  return out.str();
}

}  // namespace reachgraph::api
