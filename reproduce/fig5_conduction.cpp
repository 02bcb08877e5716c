// Figure 5 of Hrenya 2010: bounded conduction between a cold wall (x = 0, T_c = 1) and a hot wall
// (x = L_x, T_h = 4), periodic in y and z: profiles of n, T (its minimum inside the box, near the
// cold wall) and q, with the Knudsen layers (2.5 local mean free paths) shaded, and the exact
// momentum and energy balances checked on the same data.
#include "reproduce/conduction_figures.h"
#include "reproduce/figure_output.h"
#include "reproduce/recipes_common.h"

namespace grainflow::reproduce {
namespace {

std::vector<RunSpec> plan(Quality q) { return {conduction_spec("fig5", 0.0, q)}; }

FigureResult make(const FigureContext& ctx, const std::vector<RunSpec>& runs) {
  FigureResult result;
  const analysis::ConductionProfiles p = conduction_profiles(ctx, runs.front());
  write_profile_csv(p, ctx.output_dir + "/fig5.csv");
  render::ChartSpec chart;
  chart.columns = 3;
  render::Panel n = profile_panel("number density", "n σ³", p.number_density, p, render::palette[0]);
  render::Panel t = profile_panel("temperature", "T / T_c", p.temperature, p, render::palette[1]);
  render::Panel q = profile_panel("heat flux", "q_x / (T_c √(T_c/m) σ⁻²)", p.heat_flux, p, render::palette[2]);
  if (p.temperature_minimum) {
    render::MarkerLine m;
    m.position = p.temperature_minimum->position;
    m.text = "T min";
    t.markers.push_back(m);
    n.markers.push_back(m);
  }
  if (p.heat_flux_zero) {
    render::MarkerLine m;
    m.position = p.heat_flux_zero->position;
    m.text = "q = 0";
    q.markers.push_back(m);
  }
  n.legend = true;  // the density panel's top right is empty (dilute near the hot wall)
  n.legend_position = render::LegendPosition::top_right;
  chart.panels = {n, t, q};
  for (auto& f : write_chart(chart, ctx, "fig5", 2100, 750)) result.files.push_back(f);

  const double x_max = p.pressure_xx.position.back();
  const bool inside = p.temperature_minimum && p.temperature_minimum->position > p.pressure_xx.position.front() + 1.0 &&
                      p.temperature_minimum->position < 0.5 * x_max;
  result.checks.push_back(check_true(
      "the temperature minimum lies inside the box, in the cold half", inside,
      p.temperature_minimum ? "T min at x = " + format(p.temperature_minimum->position, 3) + " ± " +
                                  format(p.temperature_minimum->standard_error, 2) + " σ of L_x = " + format(x_max + 0.5, 3)
                            : "no temperature minimum found"));
  result.checks.push_back(check_true("P_xx is uniform within 1% (no force)", p.pressure_nonuniformity < 0.01,
                                     "max deviation " + format(100 * p.pressure_nonuniformity, 2) + "%"));
  result.checks.push_back(check_true("wall fluxes balance the total dissipation within 2%",
                                     p.total_energy_balance_error < 0.02,
                                     "error " + format(100 * p.total_energy_balance_error, 2) + "%"));
  // per-strip fluxes carry statistical noise: 1.3% at 2800 τ of averaging, so quick runs get 5%
  const double strip_tolerance = ctx.quality == Quality::quick ? 0.05 : 0.02;
  result.checks.push_back(check_true("dq/dx = −Γ strip by strip", p.energy_balance_error < strip_tolerance,
                                     "largest strip residual " + format(100 * p.energy_balance_error, 2) +
                                         "% of the largest strip dissipation (tolerance " +
                                         format(100 * strip_tolerance, 2) + "%)"));
  result.notes.push_back("strip width " + format(p.strip_width, 3) + "σ; halving it changes n and T in the bulk by at most " +
                         format(100 * p.resolution_change, 2) + "%");
  if (p.temperature_minimum && p.heat_flux_zero)
    result.notes.push_back("q = 0 at x = " + format(p.heat_flux_zero->position, 3) + " σ, T minimum at x = " +
                           format(p.temperature_minimum->position, 3) +
                           " σ: at Navier–Stokes order both coincide; a separation is a beyond-NS effect");
  return result;
}

}  // namespace

Recipe fig5_recipe() { return {"fig5", "Bounded conduction: n, T and q profiles", plan, make}; }

}  // namespace grainflow::reproduce
