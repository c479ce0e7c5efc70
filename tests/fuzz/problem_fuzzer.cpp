// libFuzzer harness over the offline inputs: problem JSON (solve --in,
// mission create --in) and TSPLIB files. A problem that is accepted must be
// solvable by MVA with every destination served once; anything else must be
// refused with an error naming the field.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "clients/cli/tsplib.hpp"
#include "core/error.hpp"
#include "core/routing.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"
#include "server/protocol/values_json.hpp"

using namespace uavroute;

namespace {

void check_solvable(const Problem& p) {
  if (p.uavs.empty() || p.destinations.size() > 200) return;
  const Solution s = solve_mva(p);
  std::size_t served = 0;
  for (const Route& r : s.routes)
    served += r.sequence.size();
  if (served != p.destinations.size() || !(s.lower_bound <= s.cost + 1e-6 * (1 + s.cost))) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_solvable(protocol::problem_from_json(protocol::parse_line(text)));
  } catch (const protocol::ProtocolError&) {
  } catch (const Error&) {
  }
  try {
    check_solvable(cli::problem_from_tsplib(text));
  } catch (const Error&) {
  }
  return 0;
}
