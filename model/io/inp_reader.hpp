// Reader for the thesis's panelizer input file (.inp, §3.2 and Appendix I).
#pragma once

#include <string>
#include <string_view>

#include "model/geometry/vehicle.hpp"

namespace tl::model {

// Units of a .inp file. The thesis's files are in feet with RHO in slug/ft³ (Appendix E:
// "FOR FOREIGNERS UNIT: SLUGS/AREA CUBED"); lengths, H, the pivot and VX VY VZ (per second)
// share `length_unit` ("m", "ft", "in", "cm", "mm").
struct InpUnits {
  std::string length_unit = "ft";
  std::string density_unit = "slug/ft3";  // or "kg/m3"
};

// Files larger than this are refused before they are read (a real .inp is a few kB).
inline constexpr std::size_t kMaxInputFileBytes = 16u << 20;

// Parses the text of a .inp file: header / KN NT NX KODE H RHO NPITCH PITCH / ICODE ECC /
// VX VY VZ / CX CY CZ / NCL NCR X(1..KN) R(1..KN) ESL ESR, each READ starting a new line.
// NCL/NCR: 0 natural, 1 extrapolated, 2 slope ESL/ESR, 4 vertical. KODE 0 = no wall, 1 = wall
// H below the axis; NPITCH 1 = pitch PITCH degrees; ICODE 0 circular, 1 elliptic a/b = ECC.
// Returns the vehicle in SI. Throws tl::InputError with file, line and field.
Vehicle parse_inp(std::string_view text, const std::string& file_name, const InpUnits& units = {});

// Reads and parses a file (refusing binary and oversized files).
Vehicle read_inp(const std::string& path, const InpUnits& units = {});

// Reads a whole text file for a reader: refuses a missing, unreadable, binary (NUL bytes) or
// larger-than-kMaxInputFileBytes file with tl::InputError naming it.
std::string read_text_file(const std::string& path);

}  // namespace tl::model
