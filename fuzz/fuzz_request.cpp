// libFuzzer target: one `poinsot solve` input line → parse_request → solve → the JSON answer.
// Any crash, sanitizer report, hang, or an `ok` answer that does not verify is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.hpp"
#include "json_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace poinsot;
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  const solver::Result<tools::SolveRequest> req = tools::parse_request(line);
  if (!req.ok()) {
    (void)tools::error_to_json(req.error()).dump();
    return 0;
  }
  solver::SolveOptions options;
  options.method = req->method;
  const solver::Result<solver::VerifiedProfile> r = solver::solve(req->spec, options);
  if (!r.ok()) {
    (void)tools::error_to_json(r.error()).dump();
    return 0;
  }
  fuzz::check_ok_profile(req->spec, options, r.value());
  // The answer is what the CLI prints; the samples exercise Profile::at at caller-chosen times.
  (void)tools::profile_to_json(r.value(), req->sample_times_s).dump();
  return 0;
}
