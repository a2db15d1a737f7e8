// The routes of plan jobs: submitting one (idempotent, optionally waiting
// for its end), listing, reading and cancelling jobs, and a succeeded job's
// graph (JSON, DOT, SVG), sequence (JSON, CSV) and URScript programs.
#include <limits>
#include <optional>
#include <utility>

#include "api/json_text.h"
#include "api/request_reader.h"
#include "api/result_writer.h"
#include "api/urscript_writer.h"
#include "server/job_status.h"
#include "server/plan_runner.h"
#include "server/svg_renderer.h"

#include <nlohmann/json.hpp>

// Last: httplib.h includes <resolv.h>, whose macros break Eigen headers.
#include "server/http_exchange.h"
#include "server/http_service_impl.h"

namespace reachgraph::server {

namespace {

using nlohmann::json;

constexpr std::size_t kMaxSvgBytes = 64 * 1024 * 1024;

// The forms a job's graph and sequence are written in, and the URScript
// programs' handshakes, in queryChoice's order.
enum class GraphFormat { kJson, kDot, kSvg };
enum class SequenceFormat { kJson, kCsv };
enum class UrscriptSyncChoice { kIo, kNone };

}  // namespace

void HttpService::Impl::addPlanRoutes(RouteTable& table) {
  table.add(Method::kPost, "/v1/plans",
            [this](const httplib::Request& q, httplib::Response& r) { submit(q, r); });
  table.add(
      Method::kGet, "/v1/plans",
      [this](const httplib::Request& request, httplib::Response& response) {
        bool repeated = false;
        const std::string status_word = queryParameter(request, "status", &repeated).value_or("");
        const std::optional<JobStatus> status = jobStatusFromName(status_word);  // "": every status
        if (repeated || (!status_word.empty() && !status)) {
          return sendProblem(
              response, 400, "bad-query", "Bad status",
              "status must be given once and be queued, running, succeeded, failed or cancelled");
        }
        const auto limit_text = queryParameter(request, "limit", &repeated);
        const auto limit =
            limit_text ? plainInteger(*limit_text, 1, 100) : std::optional<std::int64_t>(20);
        if (repeated || !limit) {
          return sendProblem(response, 400, "bad-query", "Bad limit",
                             "limit must be given once, a whole number 1-100");
        }
        const auto cursor_text = queryParameter(request, "cursor", &repeated);
        const auto cursor =
            cursor_text ? plainInteger(*cursor_text, 0, std::numeric_limits<std::int64_t>::max())
                        : std::optional<std::int64_t>(0);
        if (repeated || !cursor) {
          return sendProblem(response, 400, "bad-query", "Bad cursor",
                             "cursor must be given once, the next_cursor of a previous page");
        }
        json jobs = json::array();
        const auto page = store.list(status, static_cast<int>(*limit), *cursor);
        for (const JobRecord& job : page) {
          json summary = jobJson(job);
          summary.erase("result");
          jobs.push_back(std::move(summary));
        }
        json out = {{"jobs", std::move(jobs)}};
        if (static_cast<std::int64_t>(page.size()) == *limit)
          out["next_cursor"] = std::to_string(page.back().sequence);
        response.set_content(api::jsonText(out), "application/json");
      });
  table.add(Method::kGet, R"(/v1/plans/([0-9a-f]{32}))",
            [this](const httplib::Request& q, httplib::Response& r) { getJob(q, r); });
  table.add(Method::kDelete, R"(/v1/plans/([0-9a-f]{32}))",
            [this](const httplib::Request& request, httplib::Response& response) {
              const auto job = storedJob(request, response);
              if (!job) return;
              const std::string& id = job->id;
              if (!pool.cancel(id)) {
                return sendProblem(response, 409, "finished", "Job already finished",
                                   "job " + id + " is " + jobStatusName(job->status));
              }
              response.set_content(api::jsonText(jobJson(*store.get(id))), "application/json");
            });
  // The request as accepted, byte for byte: what a viewer of a job needs to
  // draw its table, and what a gateway can send again.
  table.add(Method::kGet, R"(/v1/plans/([0-9a-f]{32})/request)",
            [this](const httplib::Request& request, httplib::Response& response) {
              if (const auto job = storedJob(request, response))
                response.set_content(job->request_json, "application/json");
            });
  // The graph and the sequence of a succeeded job, in several forms.
  auto resultOf = [this](const httplib::Request& request,
                         httplib::Response& response) -> std::optional<json> {
    const auto job = storedJob(request, response);
    if (!job) return std::nullopt;
    if (job->status != JobStatus::kSucceeded) {
      sendProblem(response, 409, "no-result", "No result",
                  "job " + job->id + " is " + jobStatusName(job->status));
      return std::nullopt;
    }
    return json::parse(job->result_json);
  };
  table.add(
      Method::kGet, R"(/v1/plans/([0-9a-f]{32})/graph)",
      [this, resultOf](const httplib::Request& request, httplib::Response& response) {
        const auto choice = queryChoice(request, "format", {"json", "dot", "svg"});
        if (!choice) {
          return sendProblem(response, 400, "bad-query", "Bad format",
                             "format must be given once: json, dot or svg");
        }
        const auto format = static_cast<GraphFormat>(*choice);
        const auto result = resultOf(request, response);
        if (!result) return;
        if (format == GraphFormat::kJson)
          return response.set_content(api::jsonText((*result)["graph"]), "application/json");
        const std::string dot = api::graphDot((*result)["graph"]);
        if (format == GraphFormat::kDot) return response.set_content(dot, "text/vnd.graphviz");
        std::string svg;
        const SvgOutcome rendered = renderSvg(dot, &svg, options.svg_time_limit, kMaxSvgBytes);
        if (rendered == SvgOutcome::kTimedOut) {
          response.set_header("Retry-After", std::to_string(options.retry_after_s));
          return sendProblem(
              response, 503, "svg-timeout", "SVG took too long",
              "Graphviz's dot did not finish within the server's limit; ask for format=dot");
        }
        if (rendered != SvgOutcome::kRendered) {
          return sendProblem(response, 501, "no-graphviz", "SVG unavailable",
                             "Graphviz's dot is not installed on the server; ask for format=dot");
        }
        response.set_content(svg, "image/svg+xml");
      });
  table.add(Method::kGet, R"(/v1/plans/([0-9a-f]{32})/sequence)",
            [this, resultOf](const httplib::Request& request, httplib::Response& response) {
              const auto choice = queryChoice(request, "format", {"json", "csv"});
              if (!choice) {
                return sendProblem(response, 400, "bad-query", "Bad format",
                                   "format must be given once: json or csv");
              }
              const auto result = resultOf(request, response);
              if (!result) return;
              if (static_cast<SequenceFormat>(*choice) == SequenceFormat::kCsv)
                return response.set_content(api::sequenceCsv(*result), "text/csv");
              response.set_content(api::jsonText(json{{"rows", api::sequenceRows(*result)}}),
                                   "application/json");
            });
  table.add(
      Method::kGet, R"(/v1/plans/([0-9a-f]{32})/urscript)",
      [this, resultOf](const httplib::Request& request, httplib::Response& response) {
        bool repeated = false;
        const std::string robot = queryParameter(request, "robot", &repeated).value_or("");
        if (repeated || robot.empty()) {
          return sendProblem(response, 400, "bad-query", "Bad robot",
                             "robot is required, once: the arm whose program to send");
        }
        api::UrscriptOptions urscript;
        const auto sync = queryChoice(request, "sync", {"io", "none"});
        if (!sync) {
          return sendProblem(response, 400, "bad-query", "Bad sync",
                             "sync must be given once: io (the step handshake) or none");
        }
        urscript.sync = static_cast<UrscriptSyncChoice>(*sync) == UrscriptSyncChoice::kIo
                            ? api::UrscriptSync::kIo
                            : api::UrscriptSync::kNone;
        for (auto [name, line] : {std::pair{"sync_output", &urscript.sync_output},
                                  std::pair{"sync_input", &urscript.sync_input}}) {
          const auto text = queryParameter(request, name, &repeated);
          const auto value = text ? plainInteger(*text, 0, api::kUrscriptLastSyncLine)
                                  : std::optional<std::int64_t>(*line);
          if (repeated || !value) {
            return sendProblem(response, 400, "bad-query", std::string("Bad ") + name,
                               std::string(name) + " must be given once, a whole number 0-" +
                                   std::to_string(api::kUrscriptLastSyncLine) +
                                   ": the first of the handshake's two standard digital lines");
          }
          *line = static_cast<int>(*value);
        }
        const auto result = resultOf(request, response);
        if (!result) return;
        // A partial plan runs for the targets it reached; no sequence, no program.
        const auto sequence = result->find("sequence");
        if (sequence == result->end() || !sequence->is_array() || sequence->empty()) {
          return sendProblem(response, 409, "unsolved", "Plan not solved",
                             "the plan is not solved: there is no program to run");
        }
        std::optional<std::string> program;
        try {
          program = api::urscriptProgram(*result, robot, urscript);
        } catch (const api::NotAUniversalRobot& e) {
          return sendProblem(response, 422, "not-a-universal-robot", "Not a UR arm", e.what());
        }
        if (!program)
          return sendProblem(response, 400, "bad-query", "Bad robot",
                             "the plan has no robot named " + robot);
        response.set_content(*program, "text/plain; charset=utf-8");
      });
}

void HttpService::Impl::submit(const httplib::Request& request, httplib::Response& response) {
  if (draining || pool.stopping()) {
    response.set_header("Retry-After", std::to_string(options.retry_after_s));
    return sendProblem(response, 503, "shutting-down", "Shutting down",
                       "the server is not accepting jobs");
  }
  bool bad_wait = false, prefer = false;
  const double wait = waitSeconds(request, &bad_wait, &prefer);
  if (bad_wait)
    return sendProblem(response, 400, "bad-query", "Bad wait",
                       "wait must be a number of seconds, 0-60");
  // A refused request is thrown to the exception handler.
  const api::ReadRequest read = api::parsePlanRequest(request.body, readOptionsForHttp());
  const std::string digest = requestDigest(request.body);
  const std::string key = request.get_header_value("Idempotency-Key");
  // The store decides the key and the queue's bound at once, for every
  // replica on the database; the job is durable before the 202.
  const Submitted submitted =
      store.submit(NewJob{request.body, digest, read.request.options.seed, key}, pool.capacity());
  if (submitted.outcome == SubmitOutcome::kQueueFull) {
    response.set_header("Retry-After", std::to_string(options.retry_after_s));
    return sendProblem(response, 429, "queue-full", "Queue full",
                       "too many jobs are waiting; retry later");
  }
  const JobRecord& stored = *submitted.job;
  if (submitted.outcome == SubmitOutcome::kExisting &&
      (stored.request_digest != digest || stored.request_json != request.body)) {
    return sendProblem(response, 422, "idempotency-key-reused", "Idempotency-Key reused",
                       "this key was used with a different body");
  }
  const std::string id = stored.id;
  const bool created = submitted.outcome == SubmitOutcome::kCreated;
  waitFor(id, wait);
  if (prefer)
    response.set_header("Preference-Applied", "wait=" + std::to_string(static_cast<int>(wait)));
  const auto job = store.get(id);
  response.set_header("Location", "/v1/plans/" + id);
  response.status =
      isFinal(job->status) && wait >= 0 ? (created ? 201 : 200) : (created ? 202 : 200);
  response.set_content(api::jsonText(jobJson(*job)), "application/json");
}

std::optional<JobRecord> HttpService::Impl::storedJob(const httplib::Request& request,
                                                      httplib::Response& response) const {
  const std::string id = request.matches[1];
  auto job = store.get(id);
  if (!job) sendProblem(response, 404, "not-found", "Unknown job", "no job " + id);
  return job;
}

void HttpService::Impl::getJob(const httplib::Request& request, httplib::Response& response) {
  const std::string id = request.matches[1];
  bool bad_wait = false, prefer = false;
  const double wait = waitSeconds(request, &bad_wait, &prefer);
  if (bad_wait)
    return sendProblem(response, 400, "bad-query", "Bad wait",
                       "wait must be a number of seconds, 0-60");
  if (!storedJob(request, response)) return;
  waitFor(id, wait);
  if (prefer)
    response.set_header("Preference-Applied", "wait=" + std::to_string(static_cast<int>(wait)));
  response.set_content(api::jsonText(jobJson(*store.get(id))), "application/json");
}

}  // namespace reachgraph::server
