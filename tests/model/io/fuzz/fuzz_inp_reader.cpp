// libFuzzer target: the inp reader must refuse any input with tl::InputError, never crash or hang.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_driver.hpp"
#include "model/io/inp_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const tl::model::Vehicle v = tl::model::parse_inp(text, "fuzz.inp");
    tl::model::fuzz::mesh_and_check(v);
  } catch (const tl::InputError&) {
    // the expected refusal
  }
  return 0;
}
