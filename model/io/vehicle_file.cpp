// Chooses the reader for a vehicle file by its extension.
#include "model/io/vehicle_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "model/io/toml_vehicle.hpp"

namespace tl::model {

Vehicle load_vehicle(const std::string& path, const InpUnits& inp_units) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".inp") return read_inp(path, inp_units);
  return read_toml_vehicle(path);
}

}  // namespace tl::model
