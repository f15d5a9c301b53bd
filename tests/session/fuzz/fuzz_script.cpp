// libFuzzer target: a session script is refused with tl::InputError naming it, or every number
// it gives the session is finite and of the right sign.
#include <cstddef>
#include <cstdint>

#include "script_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = tl::fuzz::as_text(data, size);
  const auto file = tl::fuzz::scratch_dir() / "session.toml";
  tl::fuzz::write_bytes(file, bytes);
  tl::fuzz::read_or_refuse(file, bytes, [&] {
    // parse_session_script is what load_session_script runs on the text before it checks that
    // the vehicle and schedule named exist (they do not in the scratch folder).
    tl::session::fuzz::check_script(
        tl::session::parse_session_script(tl::fuzz::bytes_of(file), file));
  });
  return 0;
}
