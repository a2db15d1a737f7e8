#include "api/urscript_writer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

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

}  // namespace

std::optional<std::string> urscriptProgram(const nlohmann::json& result, const std::string& robot,
                                           const UrscriptOptions& options) {
  const auto& paths = result.at("stats").at("paths");
  if (!paths.contains(robot)) return std::nullopt;
  const auto& sequence = result.at("sequence");
  double total = 0.0;
  for (const auto& step : sequence) total += step.value("duration_s", 0.0);

  std::ostringstream out;
  const std::string name = "reachgraph_" + identifier(robot);
  out << "# reachgraph: " << robot << "'s part of the plan, " << sequence.size() << " steps, "
      << number(total, 3) << " s.\n"
      << "# Start it together with the other arm's program, both arms at home:\n"
      << "# the waits keep the two in step at every step boundary.\n"
      << "def " << name << "():\n"
      << "  def reachgraph_grip():\n    " << options.grip << "\n  end\n"
      << "  def reachgraph_release():\n    " << options.release << "\n  end\n";
  if (sequence.empty()) {
    out << "  # the plan is not solved: nothing to run\n";
  } else if (!result.value("solved", false)) {
    out << "  # a partial plan: the targets its result lists as unsolved are not reached\n";
  }
  const std::string servo_tail = ", lookahead_time=" + number(options.lookahead_time, 3) +
                                 ", gain=" + number(options.gain, 0) + ")\n";
  for (const auto& step : sequence) {
    const long long duration = ticks(step.value("duration_s", 0.0));
    out << "  # step " << step.at("step").get<int>() << ": " << seconds(duration) << " s"
        << (step.value("split", false) ? " (split: the arms run one after the other)" : "") << "\n";
    const auto found = step.find(robot);
    if (found == step.end() || found->is_null()) {
      out << "  # " << robot << " waits\n  sleep(" << seconds(duration) << ")\n";
      continue;
    }
    const auto& action = *found;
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
  out << "  stopj(2.0)\nend\n" << name << "()\n";
  return out.str();
}

}  // namespace reachgraph::api
