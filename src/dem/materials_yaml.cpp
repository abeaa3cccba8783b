#include "agri_machine_stack/dem/materials_yaml.hpp"

#include <yaml-cpp/yaml.h>

namespace agri_machine_stack {
namespace dem {

MaterialTable loadMaterials(const std::string& path) {
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw DemError(path + ": " + e.what());
  }
  MaterialTable m;
  auto need = [&](const YAML::Node& node, const std::string& key, const std::string& where) {
    if (!node[key]) throw DemError(path + ": " + where + " needs \"" + key + "\"");
    return node[key].as<double>();
  };
  try {
    if (!n["species"] || !n["species"].IsMap()) throw DemError(path + ": needs a map \"species\"");
    for (const auto& kv : n["species"]) {
      const std::string name = kv.first.as<std::string>();
      m.addSpecies({name, need(kv.second, "density", "species." + name),
                    need(kv.second, "shear_modulus", "species." + name),
                    need(kv.second, "poisson", "species." + name)});
    }
    if (!n["interactions"] || !n["interactions"].IsSequence()) throw DemError(path + ": needs a list \"interactions\"");
    size_t k = 0;
    for (const auto& i : n["interactions"]) {
      const std::string where = "interactions[" + std::to_string(k++) + "]";
      if (!i["a"] || !i["b"]) throw DemError(path + ": " + where + " needs a and b");
      const int a = m.index(i["a"].as<std::string>()), b = m.index(i["b"].as<std::string>());
      Interaction in{need(i, "restitution", where), need(i, "friction", where),
                     need(i, "rolling_friction", where)};
      if (i["surface_energy"]) in.surface_energy = i["surface_energy"].as<double>();
      m.setInteraction(a, b, in);
    }
    m.finalise();
  } catch (const YAML::Exception& e) {
    throw DemError(path + ": " + e.what());
  } catch (const DemError& e) {
    const std::string w = e.what();
    throw DemError(w.rfind(path, 0) == 0 ? w : path + ": " + w);
  }
  return m;
}

}  // namespace dem
}  // namespace agri_machine_stack
