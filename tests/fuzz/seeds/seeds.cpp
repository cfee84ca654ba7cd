// The list of generated seed sets (seeds.hpp).
#include "seeds.hpp"

namespace fixel::fuzz {

std::vector<std::pair<std::string, Seeds>> generated_seeds() {
  return {{"raster", raster_seeds()}, {"gud_descriptor", gud_descriptor_seeds()}};
}

}  // namespace fixel::fuzz
