#include "quadtwist/io/plot.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>

#include "quadtwist/control/theory.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace quadtwist {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kInstallHint =
    "install it with 'apt-get install gnuplot-nox' (or bash scripts/setup.sh), or pass --no-plots";

/// gnuplot single-quoted string: a quote is written twice.
std::string gq(const std::string& s) { return plot::quote(s); }

/// A figure: its file stem, its size class and the gnuplot commands that draw it.
struct Figure {
  std::string name;
  bool tall = false;  ///< multi-panel
  std::string body;
  bool extra_tall = false;  ///< a grid of many panels (measured)
};

// Sizes suit a paper column (SVG, in points) and a README at 100 % (PNG, in pixels).
std::string terminal(bool png, const Figure& f, const fs::path& out) {
  if (png) {
    return fmt::format(
        "set terminal pngcairo size {} font 'DejaVu Sans,11' enhanced\nset output {}\n",
        f.extra_tall ? "900,1150"
        : f.tall     ? "900,820"
                     : "900,560",
        gq(out.string()));
  }
  return fmt::format(
      "set terminal svg size {} font 'DejaVu Sans,10' enhanced dynamic background rgb 'white'\n"
      "set output {}\n",
      f.extra_tall ? "560,740"
      : f.tall     ? "560,520"
                   : "560,360",
      gq(out.string()));
}

std::string numeric_columns(std::string body, const std::vector<std::string>* columns);

/// Writes the script, runs gnuplot on it, moves the figures into `figures_dir`. Column names
/// in the bodies become numbers of `columns` (the header of the CSV the figures read); with
/// no header they stay names, which gnuplot looks up in each file's own header.
std::vector<fs::path> render(const fs::path& figures_dir, const std::string& tag,
                             const std::string& preamble, const std::vector<Figure>& figures,
                             const std::vector<std::string>* columns) {
  const auto gnuplot = find_gnuplot();
  if (!gnuplot) throw PlotError(fmt::format("gnuplot not found: {}", kInstallHint));
  std::error_code ec;
  fs::create_directories(figures_dir, ec);
  const fs::path tmp = figures_dir / fmt::format(".partial-{}-{}", tag, ::getpid());
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) throw PlotError(fmt::format("cannot create {}: {}", tmp.string(), ec.message()));
  std::string script =
      "# quadtwist figures: gnuplot " + tag + ".gp (run from this folder)\n" + preamble;
  std::vector<std::pair<fs::path, fs::path>> moves;
  for (const Figure& f : figures) {
    for (const bool png : {true, false}) {
      const std::string file = f.name + (png ? ".png" : ".svg");
      script += terminal(png, f, tmp / file);
      script += numeric_columns(f.body, columns);
      script += "unset multiplot\nset output\nreset session\n" + preamble;
      moves.emplace_back(tmp / file, figures_dir / file);
    }
  }
  const fs::path log = tmp / "gnuplot.log";
  const plot::GnuplotRun run = plot::run_gnuplot(*gnuplot, script, log);
  if (!run.started)
    throw PlotError(fmt::format("cannot start gnuplot ({}): {}", *gnuplot, kInstallHint));
  std::ifstream lf(log);
  std::string first_error, first_line, line;
  while (std::getline(lf, line)) {
    if (first_line.empty() && line.find("line ") != std::string::npos) first_line = line;
    if (line.find("rror") != std::string::npos) {
      first_error = line;
      break;
    }
  }
  if (first_error.empty()) first_error = first_line;
  if (!run.ok()) {
    const std::string msg =
        fmt::format("gnuplot failed on {}: {}", (figures_dir / (tag + ".gp")).string(),
                    first_error.empty() ? "no message" : first_error);
    std::string kept = script;
    write_file_atomic(figures_dir / (tag + ".gp"), kept);  // keep the script to look at
    fs::remove_all(tmp, ec);
    throw PlotError(msg);
  }
  std::vector<fs::path> written;
  for (const auto& [from, to] : moves) {
    if (!fs::exists(from)) {
      fs::remove_all(tmp, ec);
      throw PlotError(fmt::format("gnuplot did not write {} ({})", to.filename().string(),
                                  first_error.empty() ? "no message" : first_error));
    }
    fs::rename(from, to);
    written.push_back(to);
  }
  // Keep the script (rewritten to point at the final figure names) for the user.
  std::string final_script = script;
  const std::string tmp_prefix = tmp.string() + "/";
  const std::string final_prefix = figures_dir.string() + "/";
  for (std::size_t pos = 0; (pos = final_script.find(tmp_prefix, pos)) != std::string::npos;) {
    final_script.replace(pos, tmp_prefix.size(), final_prefix);
    pos += final_prefix.size();
  }
  write_file_atomic(figures_dir / (tag + ".gp"), final_script);
  fs::remove_all(tmp, ec);
  return written;
}

const char* kAxisColour[3] = {"#1f77b4", "#d62728", "#2ca02c"};  // per-axis curves within a run
const char* kRotorColour[4] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};  // rotors 1..4

std::string common_preamble() {
  return "set datafile separator ','\n"
         "set datafile missing ''\n"
         "set grid lc rgb '#dddddd'\n"
         "set key top right opaque box lc rgb '#cccccc'\n"
         "set border lc rgb '#444444'\n";
}

std::string csv_ref(const fs::path& p) { return gq(p.string()); }

/// User text (scenario names, labels) inside a gnuplot single-quoted string: quotes doubled,
/// control characters dropped, so no text can end the string or the command.
std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) continue;
    out += c;
    if (c == '\'') out += '\'';
  }
  return out;
}

/// gnuplot column number of a column of the CSV's header (numbers parse faster than names),
/// or the quoted name itself when there is no header to look it up in.
std::string col(const std::string& name, const std::vector<std::string>* columns) {
  if (columns == nullptr) return gq(name);
  for (std::size_t i = 0; i < columns->size(); ++i) {
    if ((*columns)[i] == name) return std::to_string(i + 1);
  }
  throw PlotError(fmt::format(
      "timeseries.csv has no column '{}': write it again with this version (quadtwist run)", name));
}

/// Rewrites every 'name' inside a `using` clause and every column('name') into numbers.
std::string numeric_columns(std::string body, const std::vector<std::string>* columns) {
  std::string out;
  std::size_t i = 0;
  while (i < body.size()) {
    if (body.compare(i, 8, "column('") == 0) {
      const std::size_t end = body.find("')", i + 8);
      out += fmt::format("column({})", col(body.substr(i + 8, end - i - 8), columns));
      i = end + 2;
      continue;
    }
    if (body.compare(i, 7, "using '") == 0) {
      // using 'a':'b'[:'c']
      out += "using ";
      i += 6;
      while (i < body.size() && body[i] == '\'') {
        const std::size_t end = body.find('\'', i + 1);
        out += col(body.substr(i + 1, end - i - 1), columns);
        i = end + 1;
        if (i < body.size() && body[i] == ':') {
          out += ':';
          ++i;
          if (i < body.size() && body[i] != '\'') break;
        } else {
          break;
        }
      }
      continue;
    }
    out += body[i++];
  }
  return out;
}

/// The rows gnuplot reads: a copy of the run's CSV lines (header, every `stride`-th row and
/// the last row) and, for the zoomed figures, every row with t in [z0, z1]. Whole lines are
/// copied, so the layer columns at the end of a row (wind, rotors, measured state) come along.
struct PlotData {
  fs::path thin, zoom;
  std::int64_t rows = 0, thin_rows = 0;
  double t_first = 0.0, t_last = 0.0, z0 = 0.0, z1 = 0.0;
  /// End of the short zoom [z0, z_short] (~0.1 s, at least 10 rows; z1 when the rows are
  /// too sparse): sensor hold and delay are a few samples wide.
  double z_short = 0.0;
  std::vector<std::string> columns;  ///< the CSV's header
};

bool has_columns(const std::vector<std::string>& header,
                 std::initializer_list<std::string_view> names) {
  for (std::string_view n : names) {
    if (std::find(header.begin(), header.end(), n) == header.end()) return false;
  }
  return true;
}

/// t of the last row of a CSV (reads only its tail); NaN when there is none.
double last_time(const fs::path& csv) {
  std::ifstream in(csv, std::ios::binary | std::ios::ate);
  if (!in) return std::numeric_limits<double>::quiet_NaN();
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 8192);
  in.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
  const std::size_t nl = tail.rfind('\n');
  const std::string last = nl == std::string::npos ? tail : tail.substr(nl + 1);
  if (last.empty() || !(std::isdigit(static_cast<unsigned char>(last[0])) || last[0] == '-')) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return std::atof(last.c_str());
}

PlotData prepare_data(const fs::path& csv, const fs::path& figures_dir, const std::string& stem,
                      std::optional<std::pair<double, double>> zoom) {
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw PlotError(fmt::format("cannot read {}", csv.string()));
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(line);
  }
  PlotData d;
  d.rows = static_cast<std::int64_t>(lines.size()) - 1;
  if (d.rows < 2)
    throw PlotError(fmt::format("{} has fewer than 2 rows: nothing to plot", csv.string()));
  d.t_first = std::atof(lines[1].c_str());
  d.t_last = std::atof(lines.back().c_str());
  {
    std::string h = lines[0];
    if (!h.empty() && h.back() == '\r') h.pop_back();
    std::stringstream ss(h);
    std::string name;
    while (std::getline(ss, name, ',')) d.columns.push_back(name);
  }
  if (zoom) {
    d.z0 = zoom->first;
    d.z1 = zoom->second;
  } else {
    d.z0 = std::max(0.0, 0.5 * d.t_last);
    d.z1 = d.z0 + std::min(0.2, std::max(d.t_last - d.z0, 1e-3));
  }
  const std::int64_t stride = std::max<std::int64_t>(1, d.rows / 2000);
  // The zoom window needs rows: with a coarse decimation or a short run, take ~200 logged
  // rows from the middle instead.
  std::int64_t in_window = 0;
  for (std::int64_t k = 0; k < d.rows; ++k) {
    const double t = std::atof(lines[static_cast<std::size_t>(k + 1)].c_str());
    if (t >= d.z0 && t <= d.z1) ++in_window;
  }
  if (in_window < 3) {
    const std::int64_t i0 = d.rows / 2, i1 = std::min(d.rows - 1, i0 + 200);
    d.z0 = std::atof(lines[static_cast<std::size_t>(i0 + 1)].c_str());
    d.z1 = std::atof(lines[static_cast<std::size_t>(i1 + 1)].c_str());
    if (i0 == i1) {
      d.z0 = std::atof(lines[1].c_str());
      d.z1 = d.t_last;
    }
  }
  std::string thin = lines[0] + "\n", zoomed = lines[0] + "\n";
  std::int64_t in_short = 0;
  const double short_end = std::min(d.z1, d.z0 + 0.1);
  for (std::int64_t k = 0; k < d.rows; ++k) {
    const std::string& l = lines[static_cast<std::size_t>(k + 1)];
    if (k % stride == 0 || k == d.rows - 1) {
      thin += l + "\n";
      ++d.thin_rows;
    }
    const double t = std::atof(l.c_str());
    if (t >= d.z0 && t <= d.z1) zoomed += l + "\n";
    if (t >= d.z0 && t <= short_end) ++in_short;
  }
  d.z_short = in_short >= 10 ? short_end : d.z1;
  std::error_code ec;
  fs::create_directories(figures_dir, ec);
  d.thin = figures_dir / (stem + ".csv");
  d.zoom = figures_dir / (stem + "_zoom.csv");
  write_file_atomic(d.thin, thin);
  write_file_atomic(d.zoom, zoomed);
  return d;
}

/// A 1-2-5 tick step that puts at most about `ticks` labels on a span (narrow panels).
double tick_step(double span, int ticks) {
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / ticks, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  constexpr double tol = 1e-9;  // r is 2 or 5 give or take the rounding of raw / mag
  return (r <= 1.0 + tol ? 1.0 : r <= 2.0 + tol ? 2.0 : r <= 5.0 + tol ? 5.0 : 10.0) * mag;
}

/// The smallest and largest finite value of the named columns of a CSV written by
/// prepare_data, over the rows with t in [t0, t1]; NaN, NaN when there is none.
std::pair<double, double> column_range(const fs::path& csv, const std::vector<std::string>& header,
                                       std::initializer_list<std::string_view> names,
                                       double t0 = -std::numeric_limits<double>::infinity(),
                                       double t1 = std::numeric_limits<double>::infinity()) {
  std::vector<std::size_t> idx;
  for (std::string_view n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it != header.end()) idx.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::ifstream in(csv, std::ios::binary);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::string_view> cells;
  while (std::getline(in, line)) {
    cells.clear();
    std::size_t from = 0;
    for (std::size_t at; (at = line.find(',', from)) != std::string::npos; from = at + 1)
      cells.emplace_back(line.data() + from, at - from);
    cells.emplace_back(line.data() + from, line.size() - from);
    const double t = std::atof(line.c_str());
    if (!(t >= t0 && t <= t1)) continue;
    for (std::size_t k : idx) {
      if (k >= cells.size() || cells[k].empty()) continue;
      const double v = std::strtod(std::string(cells[k]).c_str(), nullptr);
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi))
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  return {lo, hi};
}

/// `set ytics` for about `ticks` labels over [lo, hi] (narrow panels: gnuplot's own choice
/// crowds them); automatic tics when the range is empty or a point.
std::string ytics_over(std::pair<double, double> range, int ticks) {
  const double span = range.second - range.first;
  if (!(span > 0.0)) return "set ytics autofreq\n";
  return fmt::format("set ytics {}\n", tick_step(span, ticks));
}

/// The figures of the realistic-world layers, each drawn when the CSV has its columns:
/// wind, rotors (thrusts and their limits), wrench (commanded, allocated, actual) and
/// measured (true against measured state, whole run and a ~0.1 s zoom).
void add_layer_figures(std::vector<Figure>& figs, const Scenario& sc, const PlotData& pd,
                       const std::string& title, const std::string& run_colour) {
  const std::vector<std::string>& h = pd.columns;
  const std::string data = csv_ref(pd.thin), zoom_data = csv_ref(pd.zoom);
  // Multi-panel figures share one left and right edge, the legend to the right of the data.
  const std::string aligned =
      "set key outside right top samplen 2\nset lmargin at screen 0.12\n"
      "set rmargin at screen 0.78\n";

  if (has_columns(h, {"wind_x", "wind_y", "wind_z"})) {
    std::string b = fmt::format(
        "set title '{}: wind (world frame)' noenhanced\nset key outside right top\n"
        "set xlabel 't [s]'\nset ylabel 'wind [m/s]'\nplot ",
        title);
    const char* ax[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      b += fmt::format("{}{} using 't':'wind_{}' with lines lw 1.5 lc rgb '{}' title 'w_{}'",
                       i ? ", \\\n  " : "", data, ax[i], kAxisColour[i], ax[i]);
    }
    figs.push_back({"wind", false, b + "\n"});
  }

  if (has_columns(h, {"f1", "f2", "f3", "f4"})) {
    const bool limits = sc.actuators.model == ActuatorModel::kRotors;
    const double f_min = sc.actuators.thrust_min(), f_max = sc.actuators.thrust_max();
    std::string b = fmt::format("set multiplot layout 2,1 title '{}: rotor thrusts' noenhanced\n{}",
                                title, aligned);
    if (limits) {
      const double pad = 0.06 * (f_max - f_min);
      b += fmt::format("set yrange [{}:{}]\n", f_min - pad, f_max + pad);
    }
    for (const bool zoom : {false, true}) {
      b += fmt::format("set title '{}'\nset ylabel 'rotor thrust [N]'\n{}",
                       zoom ? fmt::format("zoom {:.2f}–{:.2f} s", pd.z0, pd.z1) : "whole run",
                       zoom ? "set xlabel 't [s]'\n" : "unset xlabel\n");
      if (zoom) b += fmt::format("set xrange [{}:{}]\nunset key\n", pd.z0, pd.z1);
      b += "plot ";
      for (int i = 0; i < 4; ++i) {
        b += fmt::format("{}{} using 't':'f{}' with lines lw 1.2 lc rgb '{}' title 'f_{}'",
                         i ? ", \\\n  " : "", zoom ? zoom_data : data, i + 1, kRotorColour[i],
                         i + 1);
      }
      if (limits) {
        b += fmt::format(
            ", \\\n  {} with lines dt 2 lw 1.5 lc rgb 'black' title 'f_{{min}} = {:.3g} N', \\\n"
            "  {} with lines dt 4 lw 1.5 lc rgb 'black' title 'f_{{max}} = {:.3g} N'",
            f_min, f_min, f_max, f_max);
      }
      b += "\n";
    }
    figs.push_back({"rotors", true, b});
  }

  if (has_columns(h, {"u1_alloc", "u2_alloc", "u3_alloc", "u4_alloc", "u1_act", "u2_act", "u3_act",
                      "u4_act"})) {
    // The y range follows what the rotors deliver; a command beyond it runs off the panel.
    std::string b = fmt::format(
        "set multiplot layout 4,1 title '{}: commanded, allocated and actual wrench' "
        "noenhanced\n{}",
        title, aligned);
    const char* units[4] = {"u_1 thrust [N]", "u_2 [N·m]", "u_3 [N·m]", "u_4 [N·m]"};
    for (int i = 0; i < 4; ++i) {
      const int u = i + 1;
      const std::string alloc = fmt::format("u{}_alloc", u), act = fmt::format("u{}_act", u);
      const auto [lo, hi] = column_range(pd.thin, h, {alloc, act});
      if (std::isfinite(lo)) {
        const double pad = hi - lo > 1e-9 ? 0.08 * (hi - lo) : 1e-3 + 0.05 * std::abs(hi);
        b += fmt::format("set yrange [{}:{}]\n", lo - pad, hi + pad) +
             ytics_over({lo - pad, hi + pad}, 5);
      } else {
        b += "set autoscale y\nset ytics autofreq\n";
      }
      b += fmt::format(
          "set ylabel '{}'\n{}{}plot {} using 't':'u{}' with lines lw 1.2 lc rgb '{}' title "
          "'commanded', \\\n"
          "  {} using 't':'u{}_alloc' with lines lw 1.5 lc rgb '#999999' title 'allocated', "
          "\\\n"
          "  {} using 't':'u{}_act' with lines lw 1.0 lc rgb 'black' title 'actual'\n",
          units[i], i == 3 ? "set xlabel 't [s]'\n" : "unset xlabel\n", i == 0 ? "" : "unset key\n",
          data, u, run_colour, data, u, data, u);
    }
    figs.push_back({"wrench", true, b});
  }

  if (has_columns(h, {"y_x", "y_y", "y_z", "y_phi", "y_theta", "y_psi"})) {
    // Rows 1-3: the whole run, position left and attitude right. Row 4: a ~0.1 s zoom of x
    // and φ, where the sample-and-hold and the delay of each channel show. Panels are placed
    // by hand so that the legend can span the figure under the title.
    const char* name[6] = {"x", "y", "z", "phi", "theta", "psi"};
    const char* label[6] = {
        "x [m]", "y [m]", "z [m]", "{/Symbol f} [rad]", "{/Symbol q} [rad]", "{/Symbol y} [rad]"};
    const double left[2] = {0.12, 0.615}, right[2] = {0.475, 0.97};
    const double top = 0.855, bottom = 0.40, gap = 0.02, row = (top - bottom - 2 * gap) / 3;
    auto cell = [&](int c, double y0, double y1) {
      return fmt::format(
          "set lmargin at screen {:.4f}\nset rmargin at screen {:.4f}\n"
          "set bmargin at screen {:.4f}\nset tmargin at screen {:.4f}\n",
          left[c], right[c], y0, y1);
    };
    std::string b = fmt::format(
        "set multiplot title '{}: true and measured state' noenhanced\nunset key\n"
        "set format y '%.3g'\n",
        title);
    const std::string whole_tics = fmt::format("set xrange [{}:{}]\nset xtics {}\n", pd.t_first,
                                               pd.t_last, tick_step(pd.t_last - pd.t_first, 5));
    for (int c = 0; c < 2; ++c) {
      for (int r = 0; r < 3; ++r) {
        const int i = 3 * c + r;
        const double y1 = top - r * (row + gap);
        b += cell(c, y1 - row, y1) + whole_tics +
             ytics_over(column_range(pd.thin, h, {name[i], std::string("y_") + name[i]}), 4);
        b += fmt::format("set ylabel '{}'\n", label[i]);
        b += r == 0 ? fmt::format("set title '{}, whole run'\n", c == 0 ? "position" : "attitude")
                    : "unset title\n";
        b += r == 2 ? "set xlabel 't [s]'\nset format x '%g'\n" : "unset xlabel\nset format x ''\n";
        b += fmt::format(
            "plot {} using 't':'y_{}' with points pt 7 ps 0.12 lc rgb '#60000000' notitle, \\\n"
            "  {} using 't':'{}' with lines lw 1.5 lc rgb '{}' notitle\n",
            data, name[i], data, name[i], run_colour);
      }
    }
    const double z_top = 0.29, z_bottom = 0.065;
    b += fmt::format("set xrange [{}:{}]\nset xtics {}\nset format x '%g'\nset xlabel 't [s]'\n",
                     pd.z0, pd.z_short, tick_step(pd.z_short - pd.z0, 5));
    for (int c = 0; c < 2; ++c) {
      const int i = 3 * c;
      b += cell(c, z_bottom, z_top) +
           ytics_over(
               column_range(pd.zoom, h, {name[i], std::string("y_") + name[i]}, pd.z0, pd.z_short),
               5);
      b += fmt::format("set ylabel '{}'\nset title '{}, zoom {:.3f}–{:.3f} s'\n", label[i],
                       c == 0 ? "x" : "{/Symbol f}", pd.z0, pd.z_short);
      b += fmt::format(
          "plot {} using 't':'y_{}' with steps lw 1 lc rgb 'black' notitle, \\\n"
          "  {} using 't':'{}' with lines lw 1.5 lc rgb '{}' notitle\n",
          zoom_data, name[i], zoom_data, name[i], run_colour);
    }
    // The legend: a data-free panel across the figure, under the title.
    b += fmt::format(
        "set lmargin at screen 0.02\nset rmargin at screen 0.98\n"
        "set bmargin at screen 0.895\nset tmargin at screen 0.945\n"
        "unset border\nunset tics\nunset grid\nunset title\nunset xlabel\nunset ylabel\n"
        "set xrange [0:1]\nset yrange [0:1]\nset key horizontal center center samplen 3 reverse "
        "Left\n"
        "plot -1 with lines lw 1.5 lc rgb '{}' title 'true', \\\n"
        "  -1 with points pt 7 ps 0.5 lc rgb 'black' title 'measured', \\\n"
        "  -1 with steps lw 1 lc rgb 'black' title 'measured (held)'\n",
        run_colour);
    figs.push_back({"measured", true, b, true});
  }
}

}  // namespace

std::string_view controller_colour(std::string_view c) {
  if (c == "astsmc") return "#0072B2";           // blue
  if (c == "astsmc-deadband") return "#56B4E9";  // sky blue: the paper's law with the fix
  if (c == "stsmc") return "#E69F00";            // orange
  if (c == "smc") return "#D55E00";              // vermillion
  if (c == "pid") return "#009E73";              // green
  return "#555555";
}

namespace {

/// docs/realistic-world.md#faults: every figure over t shades the spans in which a fault is
/// active (t_start ≤ t < t_end), one colour per fault type, behind the curves.
void shade_faults(std::vector<Figure>& figs, const Scenario& sc) {
  if (sc.faults.empty()) return;
  std::string shade;
  for (const FaultParams& f : sc.faults) {
    const char* colour = f.type == FaultType::kRotor         ? "#D55E00"
                         : f.type == FaultType::kThrustLimit ? "#E69F00"
                                                             : "#56B4E9";
    const std::string to =
        f.t_end ? fmt::format("first {}, graph 1", *f.t_end) : std::string("graph 1, graph 1");
    shade += fmt::format(
        "set object rect from first {}, graph 0 to {} behind clip fc rgb '{}' "
        "fs transparent solid 0.15 noborder\n",
        f.t_start, to, colour);
  }
  for (Figure& fig : figs) {
    if (fig.name != "trajectory3d") fig.body = shade + fig.body;
  }
}

}  // namespace

std::vector<fs::path> plot_run(const fs::path& run_dir) {
  const fs::path csv = run_dir / "timeseries.csv";
  if (!fs::exists(csv)) {
    throw PlotError(fmt::format(
        "{} not found: figures need the time series (run without --no-timeseries)", csv.string()));
  }
  const LoadedScenario ls = load_scenario((run_dir / "scenario.yaml").string());
  const Scenario& sc = ls.scenario;
  const std::string ctrl(to_string(sc.controller.type));
  const std::string col(controller_colour(ctrl));
  const std::string title = esc(fmt::format("{} — {}", ls.name, ctrl));
  const PlotData pd = prepare_data(csv, run_dir / "figures", "plot_data", std::nullopt);
  const std::string data = csv_ref(pd.thin);
  const std::string full = data;
  const std::string zoom_data = csv_ref(pd.zoom);
  const std::int64_t last_row = pd.thin_rows;  // gnuplot counts the header line as row 0
  std::vector<Figure> figs;

  // Fig. 3 analogue.
  figs.push_back(
      {"trajectory3d", false,
       fmt::format("set title '{}: trajectory (paper Fig. 3)' noenhanced\n"
                   "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset zlabel 'z [m]' rotate parallel\n"
                   "set view 60,35\nset ticslevel 0\n"
                   "splot {} using 'x_d':'y_d':'z_d' with lines dt 2 lw 1.5 lc rgb 'black' title "
                   "'desired', \\\n"
                   "  {} using 'x':'y':'z' with lines lw 2 lc rgb '{}' title 'actual', \\\n"
                   "  {} every ::1::1 using 'x':'y':'z' with points pt 7 ps 1.5 lc rgb '#009E73' "
                   "title 'start', \\\n"
                   "  {} using 'x':'y':'z' every ::{}::{} with points pt 9 ps 1.8 lc rgb '#D55E00' "
                   "title 'end'\n",
                   title, data, data, col, full, full, last_row, last_row)});

  // Fig. 4 analogues: one panel per coordinate.
  auto panels = [&](const char* what, const std::array<std::pair<const char*, const char*>, 3>& ax,
                    const char* unit, const char* ref_label) {
    std::string b = fmt::format(
        "set multiplot layout 3,1 title '{}: {} (paper Fig. 4)' noenhanced\n", title, what);
    for (int i = 0; i < 3; ++i) {
      b += fmt::format("set ylabel '{} [{}]'\n{}", ax[static_cast<std::size_t>(i)].second, unit,
                       i == 2 ? "set xlabel 't [s]'\n" : "unset xlabel\n");
      b += fmt::format(
          "plot {} using 't':'{}_d' with lines dt 2 lw 1.5 lc rgb 'black' title '{}', \\\n"
          "  {} using 't':'{}' with lines lw 2 lc rgb '{}' title 'actual'\n",
          data, ax[static_cast<std::size_t>(i)].first, ref_label, data,
          ax[static_cast<std::size_t>(i)].first, col);
    }
    return b;
  };
  figs.push_back({"position", true,
                  panels("position", {{{"x", "x"}, {"y", "y"}, {"z", "z"}}}, "m", "desired")});
  figs.push_back(
      {"attitude", true,
       panels("attitude",
              {{{"phi", "{/Symbol f}"}, {"theta", "{/Symbol q}"}, {"psi", "{/Symbol y}"}}}, "rad",
              "command (filtered)")});

  // Errors, linear and log.
  auto errors = [&](bool log) {
    std::string b =
        fmt::format("set multiplot layout 2,1 title '{}: tracking errors{}' noenhanced\n", title,
                    log ? " (log scale)" : "");
    if (log) b += "set logscale y\nset format y '10^{%T}'\n";
    const char* pos[3] = {"x", "y", "z"};
    const char* att[3] = {"phi", "theta", "psi"};
    const char* att_sym[3] = {"{/Symbol f}", "{/Symbol q}", "{/Symbol y}"};
    b += fmt::format("set ylabel '{}position error [m]'\nunset xlabel\nplot ", log ? "|e| " : "");
    for (int i = 0; i < 3; ++i) {
      b += fmt::format(
          "{}{} using 't':({}(column('{}')-column('{}_d'))) with lines lw 1.5 lc rgb '{}' title "
          "'e_{}'",
          i ? ", \\\n  " : "", data, log ? "abs" : "", pos[i], pos[i], kAxisColour[i], pos[i]);
    }
    b += fmt::format("\nset ylabel '{}attitude error [rad]'\nset xlabel 't [s]'\nplot ",
                     log ? "|e| " : "");
    for (int i = 0; i < 3; ++i) {
      b += fmt::format(
          "{}{} using 't':({}(column('{}')-column('{}_d'))) with lines lw 1.5 lc rgb '{}' title "
          "'e_{{{}}}'",
          i ? ", \\\n  " : "", data, log ? "abs" : "", att[i], att[i], kAxisColour[i], att_sym[i]);
    }
    return b + "\n";
  };
  figs.push_back({"errors", true, errors(false)});
  figs.push_back({"errors_log", true, errors(true)});

  // Inputs, whole run and a zoomed window where the chattering is visible.
  auto inputs = [&](bool zoom) {
    const double z0 = pd.z0, z1 = pd.z1;
    std::string b =
        fmt::format("set multiplot layout 4,1 title '{}: control inputs{}' noenhanced\n", title,
                    zoom ? fmt::format(" (zoom {:.2f}–{:.2f} s)", z0, z1) : std::string());
    b += "unset key\n";
    if (zoom) b += fmt::format("set xrange [{}:{}]\n", z0, z1);
    const char* names[4] = {"u1", "u2", "u3", "u4"};
    const char* units[4] = {"u_1 thrust [N]", "u_2 [N·m]", "u_3 [N·m]", "u_4 [N·m]"};
    for (int i = 0; i < 4; ++i) {
      b += fmt::format(
          "set ylabel '{}'\n{}plot {} using 't':'{}' with lines lw 1.2 lc rgb '{}' notitle\n",
          units[i], i == 3 ? "set xlabel 't [s]'\n" : "unset xlabel\n", zoom ? zoom_data : data,
          names[i], col);
    }
    return b;
  };
  figs.push_back({"inputs", true, inputs(false)});
  figs.push_back({"inputs_zoom", true, inputs(true)});

  if (sc.controller.type != ControllerType::kPid) {
    std::string b = fmt::format(
        "set multiplot layout 2,1 title '{}: sliding variables |s| (log scale)' noenhanced\n"
        "set logscale y\nset format y '10^{{%T}}'\n",
        title);
    const char* pos[3] = {"x", "y", "z"};
    const char* att[3] = {"phi", "theta", "psi"};
    const char* att_sym[3] = {"{/Symbol f}", "{/Symbol q}", "{/Symbol y}"};
    b += "set ylabel '|s| position [m/s]'\nunset xlabel\nplot ";
    for (int i = 0; i < 3; ++i) {
      b += fmt::format(
          "{}{} using 't':(abs(column('s_{}'))) with lines lw 1.2 lc rgb '{}' title 's_{}'",
          i ? ", \\\n  " : "", data, pos[i], kAxisColour[i], pos[i]);
    }
    b += "\nset ylabel '|s| attitude [rad/s]'\nset xlabel 't [s]'\nplot ";
    for (int i = 0; i < 3; ++i) {
      b += fmt::format(
          "{}{} using 't':(abs(column('s_{}'))) with lines lw 1.2 lc rgb '{}' title 's_{{{}}}'",
          i ? ", \\\n  " : "", data, att[i], kAxisColour[i], att_sym[i]);
    }
    figs.push_back({"sliding", true, b + "\n"});
  }

  if (sc.controller.type == ControllerType::kAstsmc ||
      sc.controller.type == ControllerType::kStsmc) {
    const Vec6 delta = DisturbanceModel(sc.disturbance).derivative_bound();
    std::string b = fmt::format(
        "set multiplot layout 2,1 title '{}: super-twisting gains' noenhanced\n"
        "set key outside right top\nset lmargin at screen 0.09\nset rmargin at screen 0.70\n",
        title);
    const char* ax[6] = {"x", "y", "z", "phi", "theta", "psi"};
    const char* sym[6] = {"x", "y", "z", "{/Symbol f}", "{/Symbol q}", "{/Symbol y}"};
    const char* dash[6] = {"1", "1", "1", "2", "2", "2"};
    const char* colour[6] = {kAxisColour[0], kAxisColour[1], kAxisColour[2],
                             kAxisColour[0], kAxisColour[1], kAxisColour[2]};
    for (int g = 1; g <= 2; ++g) {
      b += fmt::format("set ylabel '{{/Symbol l}}_{} [-]'\n{}plot ", g,
                       g == 2 ? "set xlabel 't [s]'\n" : "unset xlabel\n");
      for (int i = 0; i < 6; ++i) {
        b += fmt::format(
            "{}{} using 't':'lambda{}_{}' with lines lw 1.5 dt {} lc rgb '{}' title '{}'",
            i ? ", \\\n  " : "", data, g, ax[i], dash[i], colour[i], sym[i]);
      }
      if (g == 1 && sc.controller.type == ControllerType::kAstsmc) {
        // The eq. (24) bound per distinct value (position and attitude usually differ).
        std::vector<double> drawn;
        for (int i = 0; i < 6; ++i) {
          const double bound =
              lambda1_bound(sc.controller.epsilon[i], sc.controller.chi[i], delta[i]);
          if (!std::isfinite(bound)) continue;
          bool seen = false;
          for (double d : drawn) seen = seen || std::abs(d - bound) < 1e-3;
          if (seen) continue;
          drawn.push_back(bound);
          b += fmt::format(
              ", \\\n  {} with lines dt 3 lw 2 lc rgb 'black' title 'eq. (24) bound {:.3f}'", bound,
              bound);
        }
      }
      b += "\n";
    }
    figs.push_back({"gains", true, b});
  }
  add_layer_figures(figs, sc, pd, title, col);
  shade_faults(figs, sc);
  return render(run_dir / "figures", "plot", common_preamble(), figs, &pd.columns);
}

std::vector<fs::path> plot_comparison(const fs::path& out_dir, const std::string& prefix,
                                      const std::string& title_text,
                                      const std::vector<ComparedRun>& runs_in) {
  const std::string title = esc(title_text);
  std::vector<ComparedRun> runs = runs_in;
  std::vector<std::string> bar_labels;
  for (ComparedRun& r : runs) {
    std::string bar;
    for (char c : r.label) {
      if (c != '"' && static_cast<unsigned char>(c) >= 0x20) bar += c;
    }
    bar_labels.push_back(bar);
    r.label = esc(r.label);
  }
  std::vector<Figure> figs;
  auto each = [&](auto&& fn) {
    std::string s;
    for (std::size_t i = 0; i < runs.size(); ++i) s += (i ? ", \\\n  " : "") + fn(runs[i], i);
    return s;
  };
  // One zoom window for all: 0.2 s from the middle of the shortest run.
  double t_min = std::numeric_limits<double>::infinity();
  for (const ComparedRun& r : runs)
    t_min = std::min(t_min, last_time(r.run_dir / "timeseries.csv"));
  if (!std::isfinite(t_min)) t_min = 0.0;
  const double zoom0 = 0.5 * t_min, zoom1 = zoom0 + std::min(0.2, std::max(0.5 * t_min, 1e-3));
  std::vector<std::string> data, zoom_data;
  double zoom_from = zoom0, zoom_to = zoom1;
  // Column numbers when every run has the same header; otherwise gnuplot reads the names.
  std::vector<std::string> header;
  bool same_header = true;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const PlotData pd =
        prepare_data(runs[i].run_dir / "timeseries.csv", out_dir / "figures",
                     fmt::format("{}_data_{}", prefix, i), std::make_pair(zoom0, zoom1));
    if (i == 0) {
      zoom_from = pd.z0;
      zoom_to = pd.z1;
      header = pd.columns;
    }
    same_header = same_header && pd.columns == header;
    data.push_back(csv_ref(pd.thin));
    zoom_data.push_back(csv_ref(pd.zoom));
  }
  auto colour = [](const ComparedRun& r) { return std::string(controller_colour(r.controller)); };

  figs.push_back(
      {prefix + "_trajectory3d", false,
       fmt::format(
           "set title '{}: trajectories' noenhanced\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
           "set zlabel 'z [m]' rotate parallel\nset view 60,35\nset ticslevel 0\n"
           "splot {} using 'x_d':'y_d':'z_d' with lines dt 2 lw 1.5 lc rgb 'black' title "
           "'desired', \\\n  {}\n",
           title, data.front(), each([&](const ComparedRun& r, std::size_t i) {
             return fmt::format(
                 "{} using 'x':'y':'z' with lines lw 1.5 lc rgb '{}' title '{}' noenhanced",
                 data[i], colour(r), r.label);
           }))});
  {
    std::string b =
        fmt::format("set multiplot layout 3,1 title '{}: position' noenhanced\n", title);
    const char* ax[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      b += fmt::format(
          "set ylabel '{} [m]'\n{}plot {} using 't':'{}_d' with lines dt 2 lw 1.5 lc rgb 'black' "
          "title 'desired', \\\n  {}\n",
          ax[a], a == 2 ? "set xlabel 't [s]'\n" : "unset xlabel\n", data.front(), ax[a],
          each([&](const ComparedRun& r, std::size_t i) {
            return fmt::format(
                "{} using 't':'{}' with lines lw 1.5 lc rgb '{}' title '{}' noenhanced", data[i],
                ax[a], colour(r), r.label);
          }));
    }
    figs.push_back({prefix + "_position", true, b});
  }
  figs.push_back(
      {prefix + "_error", false,
       fmt::format(
           "set title '{}: position error norm' noenhanced\nset logscale y\nset format y "
           "'10^{{%T}}'\n"
           "set xlabel 't [s]'\nset ylabel '||e_p|| [m]'\nplot {}\n",
           title, each([&](const ComparedRun& r, std::size_t i) {
             return fmt::format(
                 "{} using 't':(sqrt((column('x')-column('x_d'))**2+(column('y')-column('y_d'))**2+"
                 "(column('z')-column('z_d'))**2)) with lines lw 1.5 lc rgb '{}' title '{}' "
                 "noenhanced",
                 data[i], colour(r), r.label);
           }))});
  for (const bool zoom : {false, true}) {
    std::string b = fmt::format(
        "set multiplot layout 4,1 title '{}: control inputs{}' noenhanced\n", title,
        zoom ? fmt::format(" (zoom {:.2f}–{:.2f} s)", zoom_from, zoom_to) : std::string());
    if (zoom) b += fmt::format("set xrange [{}:{}]\n", zoom_from, zoom_to);
    const char* names[4] = {"u1", "u2", "u3", "u4"};
    const char* units[4] = {"u_1 [N]", "u_2 [N·m]", "u_3 [N·m]", "u_4 [N·m]"};
    for (int u = 0; u < 4; ++u) {
      b +=
          fmt::format("set ylabel '{}'\n{}plot {}\n", units[u],
                      u == 3 ? "set xlabel 't [s]'\n" : "unset xlabel\n",
                      each([&](const ComparedRun& r, std::size_t i) {
                        const std::string& src = zoom ? zoom_data[i] : data[i];
                        return fmt::format(
                            "{} using 't':'{}' with lines lw 1.2 lc rgb '{}' title '{}' noenhanced",
                            src, names[u], colour(r), r.label);
                      }));
    }
    figs.push_back({prefix + (zoom ? "_inputs_zoom" : "_inputs"), true, b});
  }
  // Bar chart of the main metrics: one bar per run, the run's colour.
  {
    const fs::path dat = out_dir / "figures" / (prefix + "_metrics.dat");
    std::string table = "# label colour settling_time rmse_steady chattering_u1 chattering_u2\n";
    for (const ComparedRun& r : runs) {
      auto v = [](double x) {
        return std::isfinite(x) ? fmt::format("{}", x) : std::string("NaN");
      };
      unsigned colour_int = 0;
      std::sscanf(std::string(controller_colour(r.controller)).c_str() + 1, "%x", &colour_int);
      table += fmt::format(
          "\"{}\" {} {} {} {} {}\n", bar_labels[static_cast<std::size_t>(&r - runs.data())],
          colour_int, v(r.settling_time), v(r.rmse_steady), v(r.chattering_u1), v(r.chattering_u2));
    }
    std::error_code ec;
    fs::create_directories(out_dir / "figures", ec);
    write_file_atomic(dat, table);
    std::string b = fmt::format(
        "set multiplot layout 2,2 title '{}: metrics (no settling/RMSE bar: never settled or "
        "diverged)' "
        "noenhanced\n"
        "set datafile separator whitespace\nset style fill solid 0.85 border -1\nset boxwidth 0.6\n"
        "set xtics rotate by -30\nunset key\nset yrange [0:*]\n",
        title);
    const char* cols[4] = {"settling time [s]", "steady RMSE ||e_p|| [m]", "chattering u_1 [N/s]",
                           "chattering u_2 [N·m/s]"};
    for (int c = 0; c < 4; ++c) {
      if (c == 1) b += "set logscale y\nset yrange [*:*]\nset format y '10^{%T}'\n";
      bool any = false;  // gnuplot stops on a panel with no defined value
      for (const ComparedRun& r : runs) {
        const double v[4] = {r.settling_time, r.rmse_steady, r.chattering_u1, r.chattering_u2};
        any = any || (std::isfinite(v[c]) && (c == 0 || v[c] > 0.0));
      }
      if (!any) {
        b += fmt::format(
            "set title '{}'\nunset logscale y\nset format y '%g'\nunset ytics\nset yrange [0:1]\n"
            "set xrange [0:1]\nunset xtics\n"
            "set label 1 'no run has a value' at graph 0.5,0.5 center\nplot -1 notitle\n"
            "unset label 1\nset xrange [*:*]\nset xtics\nset ytics\n{}",
            cols[c], c >= 1 ? "set logscale y\nset yrange [*:*]\nset format y '10^{%T}'\n" : "");
        continue;
      }
      b += fmt::format(
          "set title '{}'\nplot {} using 0:{}:(0.6):2:xtic(1) with boxes lc rgb variable\n",
          cols[c], gq(dat.string()), 3 + c);
    }
    figs.push_back({prefix + "_metrics", true, b});
  }
  return render(out_dir / "figures", prefix, common_preamble(), figs,
                same_header ? &header : nullptr);
}

}  // namespace quadtwist
