// libFuzzer target: a rig file named by a session script is refused with tl::InputError naming
// the rig file, or gives a rig and mock whose every number is finite and of the right sign.
#include <cstddef>
#include <cstdint>

#include "script_check.hpp"

namespace {

// A script that is valid with any valid rig: a refusal can only be the rig file's.
constexpr std::string_view kScript = R"([session]
kind = "tare"
rig = "rig.toml"

[tare]
speeds = [4, 8, 12]
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = tl::fuzz::as_text(data, size);
  const auto rig = tl::fuzz::scratch_dir() / "rig.toml";
  const auto script = tl::fuzz::scratch_dir() / "rig-session.toml";
  tl::fuzz::write_bytes(rig, bytes);
  tl::fuzz::read_or_refuse(rig, bytes, [&] {
    tl::session::fuzz::check_script(tl::session::parse_session_script(std::string(kScript), script));
  });
  return 0;
}
