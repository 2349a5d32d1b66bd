// libFuzzer target: untrusted bytes -> the job parser, as the daemon and `ghostflowd run` see them.
//
//   bytes -> spec::parse_json_input (bounded parse) -> spec::SweepPlan / spec::expand_sweep
//         -> spec::parse_job -> spec::normalised_spec -> dump; or the spec_error JSON -> dump
//
// spec::SpecException is the parser's one way of saying "invalid job" and is caught. Anything
// else (another exception, a crash, an ASan or UBSan report, a timeout, memory past -rss_limit_mb)
// is a finding. On top of that the target checks what the service relies on:
//   - every dump (normalised spec, error JSON) succeeds with error_handler_t::replace and reads
//     back as JSON;
//   - an error JSON has {"error": {code, message, path}, "errors": [...]} with at most
//     max_reported_errors + 1 entries;
//   - the normalised spec of an accepted job is itself an accepted job whose normalised spec is
//     the same document (a result's "spec" can be submitted again). Jobs with membrane.physical
//     are left out of this check: their normalised spec echoes physical next to the G derived
//     from it, which parse_job refuses by design (conflicting_fields).
// A failed check prints what it saw and calls abort(), which libFuzzer reports as a crash.
#include "spec/job_spec.hpp"
#include "spec/normalised_spec.hpp"
#include "spec/json_input.hpp"
#include "spec/spec_error.hpp"
#include "spec/sweep.hpp"
#include "wire/result_json.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <variant>

namespace {

using json = nlohmann::json;
namespace spec = ghostflow::spec;

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_job_parser finding: %s\n%s\n", what, detail.substr(0, 4000).c_str());
  std::abort();
}

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

// A dump made with replace is valid UTF-8 JSON: it must read back.
void check_reads_back(const std::string& text, const char* what) {
  const json back = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (back.is_discarded()) finding(what, text);
}

void check_error_json(const spec::SpecException& e) {
  const json j = ghostflow::wire::spec_error_json(e);
  const std::string text = dump(j);
  check_reads_back(text, "spec_error_json does not read back");
  if (!j.is_object() || !j.contains("error") || !j["error"].is_object() || !j.contains("errors") ||
      !j["errors"].is_array())
    finding("spec_error_json has the wrong shape", text);
  for (const char* key : {"code", "message", "path"})
    if (!j["error"].contains(key) || !j["error"][key].is_string()) finding("spec_error_json: error lacks a string field", text);
  if (j["errors"].size() > spec::max_reported_errors + 1) finding("more errors reported than max_reported_errors + 1", text);
  if (e.errors().empty()) finding("SpecException without errors", text);
  (void)e.what();
}

// parse_job + normalised_spec + dump, and the round trip of the normalised spec.
void check_job(const json& job) {
  try {
    const ghostflow::sim::Scene scene = spec::parse_job(job);
    const json normalised = spec::normalised_spec(scene, job);
    const std::string text = dump(normalised);
    check_reads_back(text, "normalised spec does not read back");
    const json::json_pointer physical("/capsule/membrane/physical");
    if (job.is_object() && job.contains(physical)) return;
    ghostflow::sim::Scene again;
    try {
      again = spec::parse_job(normalised);
    } catch (const spec::SpecException& e) {
      finding("the normalised spec of an accepted job is refused", text + "\n" + e.what());
    }
    const std::string text_again = dump(spec::normalised_spec(again, normalised));
    if (text_again != text) finding("normalised spec is not a fixed point", text + "\n" + text_again);
  } catch (const spec::SpecException& e) {
    check_error_json(e);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto parsed = spec::parse_json_input(text);
  if (const auto* error = std::get_if<spec::JsonInputError>(&parsed)) {
    if (error->code != "malformed_json" && error->code != "json_too_complex")
      finding("parse_json_input: unexpected error code", error->code);
    // Messages quote the input as printable ASCII and \xNN only.
    for (const char c : error->message)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
        finding("parse_json_input: message holds a byte that is not printable ASCII", error->message);
    return 0;
  }
  const json& job = std::get<json>(parsed);

  // The plan alone, as the daemon's sweep endpoint uses it (child by child).
  try {
    const spec::SweepPlan plan(job);
    if (plan.size() == 0 || plan.size() > spec::max_sweep_children) finding("sweep plan size out of bounds", dump(job));
    // The first and the last child, each validated on its own.
    check_job(plan.child(0).job);
    if (plan.size() > 1) check_job(plan.child(plan.size() - 1).job);
  } catch (const spec::SpecException& e) {
    check_error_json(e);
  }

  // Every child, as expand_sweep validates them; then each accepted child through the whole path.
  try {
    const auto children = spec::expand_sweep(job);
    if (children.empty() || children.size() > spec::max_sweep_children) finding("expand_sweep: child count out of bounds", dump(job));
    for (const auto& child : children) {
      (void)spec::describe_settings(child);
      check_job(child.job);
    }
  } catch (const spec::SpecException& e) {
    check_error_json(e);
  }

  // The document as one job (what `ghostflowd run` does; a "sweep" key is an error there).
  check_job(job);
  return 0;
}
