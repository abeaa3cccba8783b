#include <algorithm>
#include <cmath>
#include <fstream>

#include "agri_machine_stack/dem/soil_bin_run.hpp"
#include "agri_machine_stack/quality/seedbed_indices.hpp"

namespace agri_machine_stack {
namespace dem {
namespace {

/// Every straw as the segment between its end spheres' centres (for plots before/after).
void writeStraw(const Simulation& sim, const std::string& path) {
  std::ofstream f(path);
  f << "straw,x0_m,y0_m,z0_m,x1_m,y1_m,z1_m,mass_kg\n";
  const auto& p = sim.particles();
  for (size_t k = 0; k < sim.clumps().size(); ++k) {
    const auto& c = sim.clumps()[k];
    if (c.members.empty()) continue;
    const uint32_t a = c.members.front(), b = c.members.back();
    f << k << "," << p.x[a] << "," << p.y[a] << "," << p.z[a] << "," << p.x[b] << "," << p.y[b]
      << "," << p.z[b] << "," << c.mass << "\n";
  }
}

}  // namespace

nlohmann::json SoilBinRun::summary(const SoilBinResults& r) const {
  nlohmann::json j;
  j["scenario"] = cfg_.file;
  j["n_particles"] = sim_->particles().size();
  j["n_straw"] = n_straw_;
  j["tool"] = rotor_.source;
  j["dt"] = sim_->dt();
  j["simulated_s"] = sim_->time();
  j["pass_s"] = sim_->time() - t_pass0_;
  j["settle_s"] = settle_time_;
  j["porosity_tilled"] = bed_.tilled.reached;
  j["porosity_pan"] =
      cfg_.bed.pan_depth > 0 ? nlohmann::json(bed_.pan.reached) : nlohmann::json(nullptr);
  j["porosity_tilled_poured"] = bed_.tilled.poured;
  j["porosity_pan_poured"] =
      cfg_.bed.pan_depth > 0 ? nlohmann::json(bed_.pan.poured) : nlohmann::json(nullptr);
  j["bed_order_q6"] = q6_;
  j["bed_from_cache"] = bed_from_cache_;
  j["bed_cache_file"] = bed_file_.empty() ? nlohmann::json(nullptr) : nlohmann::json(bed_file_);
  j["flatness_before_mm"] = flatness_before_mm_;
  j["flatness_mm"] = r.flatness_mm;
  j["flatness_lines"] = r.flatness_lines;
  j["straw_cleaning_rate_percent"] =
      r.cleaning_percent ? nlohmann::json(*r.cleaning_percent) : nlohmann::json(nullptr);
  j["straw_burial_rate_percent"] =
      r.straw_burial_percent ? nlohmann::json(*r.straw_burial_percent) : nlohmann::json(nullptr);
  j["surface_straw_before_kg"] = surface_straw_before_;
  j["bonds"] = n_bonds_;
  j["bonds_broken"] = sim_->topology().brokenBonds();
  j["worked_soil_breakage_rate_percent"] = r.worked_breakage_percent
                                               ? nlohmann::json(*r.worked_breakage_percent)
                                               : nlohmann::json(nullptr);
  j["worked_breakage_by_band"] = nlohmann::json::array();
  for (size_t k = 0; k < r.band_y.size(); ++k) {
    const auto& b = r.band_breakage_percent[k];
    j["worked_breakage_by_band"].push_back(
        {{"y_m", r.band_y[k]},
         {"soil_kg", r.band_soil_kg[k]},
         {"percent", b ? nlohmann::json(*b) : nlohmann::json()}});
  }
  j["active_region"] = cfg_.window.enabled;
  j["clods"] = r.clod_d.size();
  j["lost_particles"] = sim_->lostParticles().count();
  j["lost_mass_kg"] = sim_->lostParticles().mass();
  j["soil_breakage_rate_percent"] =
      r.clod_d.empty() ? 0.0 : quality::soilBreakageRate(r.clod_d, r.clod_m);
  j["surface_soil_burial_rate_percent_per_box"] = r.burial;
  j["box_tilled_soil_before_kg_per_box"] = tracer_before_;
  j["box_tilled_soil_kept_percent_per_box"] = r.box_soil_kept;
  auto opt = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  j["entry_sill_top_m"] = opt(sill_top_);
  j["exit_sill_top_m"] = opt(exit_sill_top_);
  j["open_furrow_particles_dug"] = cfg_.open_furrow ? nlohmann::json(furrow_removed_) : nullptr;
  j["soil_moving_percent_at_measure"] = r.soil_moving_percent;
  j["strip_soil_before_kg"] = strip_.massBefore();
  j["strip_soil_kept_percent"] = opt(r.strip_kept_percent);
  if (const auto& w = r.strip_whereabouts) {
    j["strip_soil_beside_plus_y_percent"] = w->beside_plus_y;
    j["strip_soil_beside_minus_y_percent"] = w->beside_minus_y;
    j["strip_soil_out_of_bin_percent"] = w->out_of_bin;
    const auto& d = w->displacement;
    j["strip_soil_displacement_p10_p50_p90_m"] = {{"x", d[0]}, {"y", d[1]}, {"z", d[2]}};
  } else {
    for (const char* k : {"strip_soil_beside_plus_y_percent", "strip_soil_beside_minus_y_percent",
                          "strip_soil_out_of_bin_percent", "strip_soil_displacement_p10_p50_p90_m"})
      j[k] = nullptr;
  }
  j["strip_surface_level_before_m"] = opt(strip_level_before_);
  j["strip_soil_porosity_before"] = opt(strip_porosity_before_);
  j["strip_soil_porosity_after"] = opt(r.strip_porosity_after);
  j["strip_surface_level_after_m"] = opt(r.strip_level_after);
  if (!r.slices.empty()) {
    // Lateral: towards the side the bodies turn their slices to (the furrow of the body ahead).
    auto each = [&](auto value) {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& m : r.slices)
        a.push_back(m ? nlohmann::json(value(*m)) : nlohmann::json(nullptr));
      return a;
    };
    using Moved = FurrowSlice::Moved;
    j["slice_lateral_displacement_m"] =
        each([&](const Moved& m) { return rotor_.turn_side * m.displacement.y(); });
    j["slice_forward_displacement_m"] = each([](const Moved& m) { return m.displacement.x(); });
    j["slice_top_layer_z_m"] = each([](const Moved& m) { return m.top_z; });
    j["slice_middle_z_m"] = each([](const Moved& m) { return m.middle_z; });
    j["plough_working_width_m"] = rotor_.cut_y.front().second - rotor_.cut_y.front().first;
  }
  j["bin_m"] = {cfg_.bed.length, cfg_.bed.width, cfg_.bed.tilled_depth + cfg_.bed.pan_depth};
  const auto wx = workedX();
  const auto sy = stripY();
  j["worked_x_m"] = {wx.first, wx.second};
  j["strip_y_m"] = {sy.first, sy.second};
  return j;
}

void writeHeightmapCsv(const Heightmap& h, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw DemError(path + ": cannot write");
  f << "# surface height (m) as a profilometer sees it: where a vertical probe through the cell's "
       "centre first meets a "
       "soil particle (ray-sphere), soil in flight (after the pass: faster than "
       "output.surface_max_speed) left out; a "
       "probe that meets none stops on the floor (0)\n";
  f << "x_m,y_m,z_m\n";
  for (int j = 0; j < h.ny; ++j) {
    for (int i = 0; i < h.nx; ++i) {
      const size_t c = static_cast<size_t>(j) * h.nx + i;
      f << h.x0 + (i + 0.5) * h.cell << "," << h.y0 + (j + 0.5) * h.cell << ",";
      if (h.valid[c]) f << h.height[c];
      f << "\n";
    }
  }
}

void SoilBinRun::writeBefore(const std::string& dir) const {
  writeHeightmapCsv(before_, dir + "/heightmap_before.csv");
  writeStraw(*sim_, dir + "/straw_before.csv");
}

void SoilBinRun::writeAfter(const SoilBinResults& r, const std::string& dir) const {
  writeHeightmapCsv(r.surface, dir + "/heightmap_after.csv");
  writeStraw(*sim_, dir + "/straw_after.csv");
  std::ofstream bcsv(dir + "/straw_boxes.csv");
  bcsv << "box,x0_m,x1_m,straw_before,straw_after,cleaning_rate_percent\n";
  for (size_t k = 0; k < boxes_.size(); ++k) {
    const double eta =
        straw_before_[k] > 0 ? 100.0 * (1 - r.straw_after[k] / straw_before_[k]) : 0.0;
    bcsv << k << "," << boxes_[k].x0 << "," << boxes_[k].x1 << "," << straw_before_[k] << ","
         << r.straw_after[k] << "," << eta << "\n";
  }
  std::ofstream tracer_csv(dir + "/tracer_boxes.csv");
  tracer_csv.precision(12);  // masses of a few grams: eq (15) recomputed from them agrees to 1e-9
  tracer_csv << "box,x0_m,x1_m,layer,mass_top_third_kg,mass_middle_third_kg,mass_bottom_third_kg\n";
  for (size_t b = 0; b < boxes_.size(); ++b) {
    for (int l = 0; l < 3; ++l) {
      const auto& m = r.tracer_mass[b][l];
      tracer_csv << b << "," << boxes_[b].x0 << "," << boxes_[b].x1 << "," << l << "," << m[0]
                 << "," << m[1] << "," << m[2] << "\n";
    }
  }
  std::ofstream ccsv(dir + "/clods.csv");
  ccsv << "diameter_m,mass_kg\n";
  for (size_t k = 0; k < r.clod_d.size(); ++k) ccsv << r.clod_d[k] << "," << r.clod_m[k] << "\n";
  // The worked volume's soil by clod (the breakage rate's sieve curve).
  std::ofstream wcsv(dir + "/worked_clods.csv");
  wcsv << "diameter_m,mass_in_worked_volume_kg\n";
  wcsv.precision(12);
  for (size_t k = 0; k < r.worked_clod_d.size(); ++k)
    wcsv << r.worked_clod_d[k] << "," << r.worked_clod_m[k] << "\n";
}

void SoilBinRun::linesOf(const Heightmap& h, SoilBinResults& r) const {
  // Transverse lines (along y) of the surface over the worked length and the strip.
  const auto wx = workedX();
  const auto sy = stripY();
  for (int i = 0; i < h.nx; ++i) {
    const double x = h.x0 + (i + 0.5) * h.cell;
    if (x < wx.first || x > wx.second) continue;
    std::vector<double> l, ly;
    for (int j = 0; j < h.ny; ++j) {
      const double y = h.y0 + (j + 0.5) * h.cell;
      const size_t c = static_cast<size_t>(j) * h.nx + i;
      if (y >= sy.first && y <= sy.second && h.valid[c]) {
        l.push_back(h.height[c]);
        ly.push_back(y);
      }
    }
    if (l.size() >= 2) {
      r.profiles.push_back(l);
      r.profile_x.push_back(x);
      r.profile_y.push_back(ly);
    }
  }
}

SoilBinResults SoilBinRun::measure() const {
  SoilBinResults r;
  r.surface = surface(cfg_.surface_max_speed);
  r.straw_after = strawNow();
  try {
    r.cleaning_percent = quality::strawCleaningRate(straw_before_, r.straw_after);
  } catch (const quality::QualityError&) {
  }
  linesOf(r.surface, r);
  const auto wx = workedX();
  const auto sy = stripY();
  r.flatness_lines = static_cast<int>(r.profiles.size());
  r.flatness_mm = flatnessMillimetres(r.profiles);
  // Tracer-layer masses per box: for each tracer sublayer (0 = the settled tilled layer's
  // top third), its mass in the top, middle and bottom third of the settled tilled layer's
  // depth (anything below its bottom third, into the furrow, counts as bottom). Surface-soil
  // burial (PLOW eq 15): layer 0 in the bottom third over all of layer 0 in the box.
  const double third = (tilled_top_ - tilled_bottom_) / 3.0;
  const auto& p = sim_->particles();
  r.burial = nlohmann::json::array();
  for (const auto& box : boxes_) {
    std::array<std::array<double, 3>, 3> mass{};
    for (size_t i = 0; i < p.size(); ++i) {
      const uint32_t id = p.id[i];
      if (id >= tracer_.size() || tracer_[id] < 0) continue;
      const Vec3 x = p.position(i);
      if (!box.contains(x)) continue;
      const int k =
          x.z() < tilled_bottom_ + third ? 2 : (x.z() < tilled_bottom_ + 2.0 * third ? 1 : 0);
      mass[tracer_[id]][k] += p.mass[i];
    }
    r.tracer_mass.push_back(mass);
    double kept = 0.0;
    for (const auto& layer : mass) kept += layer[0] + layer[1] + layer[2];
    const double before = tracer_before_[r.tracer_mass.size() - 1];
    r.box_soil_kept.push_back(before > 0 ? nlohmann::json(100.0 * kept / before)
                                         : nlohmann::json(nullptr));
    const double total = mass[0][0] + mass[0][1] + mass[0][2];
    r.burial.push_back(total > 0 ? nlohmann::json(100.0 * mass[0][2] / total)
                                 : nlohmann::json(nullptr));
  }
  clodSizes(*sim_, {tilled_, pan_}, r.clod_d, r.clod_m);
  // Breakage in the worked volume: each soil particle there counts with its clod's size.
  const Box worked{wx.first, wx.second, sy.first, sy.second, mean_surface_ - cfg_.depth, 10.0};
  const ClodsInBox wc = clodsInBox(*sim_, {tilled_, pan_}, worked, 0.025);
  r.worked_clod_d = wc.d;
  r.worked_clod_m = wc.m;
  if (wc.all > 0) r.worked_breakage_percent = 100.0 * wc.fine / wc.all;
  const double band = cfg_.heightmap_cell;
  const int bands = static_cast<int>(std::ceil((sy.second - sy.first) / band - 1e-9));
  for (int k = 0; k < bands; ++k) {
    Box b = worked;
    b.y0 = sy.first + k * band;
    b.y1 = k + 1 == bands ? sy.second : sy.first + (k + 1) * band;
    const ClodsInBox c = clodsInBox(*sim_, {tilled_, pan_}, b, 0.025);
    r.band_y.push_back(0.5 * (b.y0 + b.y1));
    r.band_soil_kg.push_back(c.all);
    r.band_breakage_percent.push_back(c.all > 0 ? std::optional<double>(100.0 * c.fine / c.all)
                                                : std::nullopt);
  }
  r.strip_kept_percent = strip_.keptPercent(p);
  r.strip_whereabouts = strip_.whereabouts(p, sim_->lostParticles().flags());
  {
    const std::vector<uint8_t>& lost = sim_->lostParticles().flags();
    double moving = 0.0, soil = 0.0;
    for (size_t i = 0; i < p.size(); ++i) {
      if ((p.species[i] != tilled_ && p.species[i] != pan_) || (i < lost.size() && lost[i]))
        continue;
      soil += p.mass[i];
      if (p.velocity(i).norm() > cfg_.surface_max_speed) moving += p.mass[i];
    }
    if (soil > 0) r.soil_moving_percent = 100.0 * moving / soil;
  }
  for (const auto& slice : slices_)
    r.slices.push_back(slice.moved(p, sim_->lostParticles().flags()));
  r.strip_level_after = meanLevel(r.surface, wx.first, wx.second, sy.first, sy.second);
  r.strip_porosity_after =
      columnPorosity(p, {tilled_, pan_}, r.surface, wx.first, wx.second, sy.first, sy.second,
                     cfg_.bed.pan_depth, sim_->lostParticles().flags());
  if (surface_straw_before_ > 0) {
    r.straw_burial_percent =
        quality::strawBurialRate(surface_straw_before_, surfaceStrawMass(r.surface));
  }
  return r;
}

double flatnessMillimetres(const std::vector<std::vector<double>>& profiles) {
  return profiles.empty() ? 0.0 : 1000.0 * quality::seedbedFlatness(profiles);
}

}  // namespace dem
}  // namespace agri_machine_stack
