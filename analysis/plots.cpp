#include "analysis/plots.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dyadsim::analysis {

namespace {

namespace fs = std::filesystem;

std::string value(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The terminal lines for one plot: PNG, then the same plot again as SVG.
std::string both_terminals(const std::string& name, const std::string& body) {
  return "set terminal pngcairo size 900,560 noenhanced\nset output '" + name + ".png'\n" + body +
         "set terminal svg size 900,560 noenhanced\nset output '" + name + ".svg'\nreplot\n";
}

}  // namespace

void save(const fs::path& file, const std::string& text) {
  std::ofstream os(file, std::ios::binary | std::ios::trunc);
  os << text;
  os.flush();
  if (!os) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
}

PlotResult write_plots(const Analysis& a, const std::vector<ChoiceRecord>& records, const fs::path& dir) {
  const fs::path plots = dir / "plots";
  fs::create_directories(plots);
  const RunSummary& s = a.summary;
  std::vector<std::pair<std::string, std::string>> scripts;  // name, gnuplot body

  {  // Figure 3: performance by condition × decision type, mean ± SD.
    std::ostringstream d;
    d << "# condition SAME_mean SAME_sd ONE_mean ONE_sd OPPO_mean OPPO_sd\n";
    using controllers::Condition;
    for (Condition c : {Condition::kAlone, Condition::kHfop, Condition::kHrp, Condition::kRobotAlone}) {
      d << controllers::to_string(c);
      const ConditionPerformance& p = s.performance_of(c);
      for (const Summary* t : {&p.same, &p.one, &p.oppo}) d << ' ' << value(t->mean) << ' ' << value(t->sd);
      d << '\n';
    }
    save(plots / "performance.dat", d.str());
    scripts.push_back({"performance",
                       "set title 'Performance by condition and decision type (mean ± SD)'\n"
                       "set style data histogram\nset style histogram errorbars gap 2 lw 1\n"
                       "set style fill solid 0.6 border -1\nset yrange [0:1]\nset ylabel 'performance'\n"
                       "set key top left\n"
                       "plot 'performance.dat' using 2:3:xtic(1) title 'SAME', '' using 4:5 title 'ONE', "
                       "'' using 6:7 title 'OPPO'\n"});
  }
  {  // Predictor accuracy vs analysis time.
    std::ostringstream d;
    d << "# t XT XM VT VM FM SRMS 1C\n";
    const AccuracyCurve& c = a.accuracy_curve;
    for (size_t i = 0; i < c.time.size(); ++i) {
      d << c.time[i];
      for (const auto& p : c.predictors) d << ' ' << p[i];
      d << ' ' << c.first_crossing[i] << '\n';
    }
    std::string plot = "plot";
    const char* names[] = {"XT", "XM", "VT", "VM", "FM", "SRMS", "1C"};
    for (int i = 0; i < 7; ++i)
      plot += std::string(i ? "," : "") + " 'accuracy_vs_time.dat' using 1:" + std::to_string(i + 2) +
              " with linespoints title '" + names[i] + "'";
    save(plots / "accuracy_vs_time.dat", d.str());
    scripts.push_back({"accuracy_vs_time",
                       "set title 'Predictor accuracy vs analysis time (HFOP)'\nset xlabel 'analysis time after CHOICE start (s)'\n"
                       "set ylabel 'accuracy'\nset yrange [0:1]\nset key bottom right\nset arrow from 0.9,0 to 0.9,1 nohead dt 2\n" +
                           plot + "\n"});
  }
  {  // 1C accuracy and crossing time vs threshold.
    std::ostringstream d;
    d << "# threshold_fraction accuracy mean_time_s\n";
    for (const FirstCrossing& f : a.threshold_sweep) d << f.threshold_fraction << ' ' << f.accuracy << ' ' << f.mean_time << '\n';
    save(plots / "first_crossing_vs_threshold.dat", d.str());
    scripts.push_back({"first_crossing_vs_threshold",
                       "set title 'First crossing (1C): accuracy and mean crossing time vs threshold'\n"
                       "set xlabel 'X_TH / X_MAX'\nset ylabel 'accuracy'\nset y2label 'mean crossing time (s)'\n"
                       "set ytics nomirror\nset y2tics\nset yrange [0:1]\nset key bottom right\n"
                       "plot 'first_crossing_vs_threshold.dat' using 1:2 with linespoints title 'accuracy', "
                       "'' using 1:3 axes x1y2 with linespoints title 'mean crossing time'\n"});
  }
  {  // Start times of leaders and followers (HFOP and HRP): histograms, 50 ms bins.
    constexpr double kBin = 0.05;
    constexpr int kBins = 40;  // 0 to 2 s
    std::array<std::array<int, kBins>, 4> counts{};  // HFOP leader, follower, HRP leader, follower
    for (const ChoiceRecord& r : records) {
      if (r.leader < 0 || !std::isfinite(r.performance)) continue;  // analysed two-partner choices
      const int base = r.condition == controllers::Condition::kHfop ? 0 : 2;
      for (int p = 0; p < 2; ++p) {
        const int bin = static_cast<int>(std::floor(r.start_time[p] / kBin));
        if (std::isfinite(r.start_time[p]) && bin >= 0 && bin < kBins) ++counts[base + (p == r.leader ? 0 : 1)][bin];
      }
    }
    std::ostringstream d;
    d << "# bin_centre_s HFOP_leader HFOP_follower HRP_leader HRP_follower\n";
    for (int b = 0; b < kBins; ++b) {
      d << (b + 0.5) * kBin;
      for (const auto& c : counts) d << ' ' << c[b];
      d << '\n';
    }
    save(plots / "start_times.dat", d.str());
    scripts.push_back({"start_times",
                       "set title 'Starting times of leaders and followers (analysed choices)'\n"
                       "set xlabel 'start time after CHOICE start (s)'\nset ylabel 'choices per 50 ms'\n"
                       "set key top left\n"
                       "plot 'start_times.dat' using 1:2 with steps lw 2 title 'HFOP leader', "
                       "'' using 1:3 with steps lw 2 dt 2 title 'HFOP follower', "
                       "'' using 1:4 with steps lw 2 title 'HRP leader', "
                       "'' using 1:5 with steps lw 2 dt 2 title 'HRP follower'\n"});
  }

  return draw_with_gnuplot(plots, scripts);
}

PlotResult draw_with_gnuplot(const fs::path& plots, const std::vector<std::pair<std::string, std::string>>& scripts) {
  PlotResult out;
  const std::string folder = plots.filename().string();
  for (const auto& [name, body] : scripts) save(plots / (name + ".gp"), both_terminals(name, body));
  for (const auto& [name, body] : scripts) {
    // Spawned, not std::system(): system() ignores SIGINT in the caller while gnuplot runs,
    // so a Ctrl-C killed only gnuplot and the command went on without its plots.
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addchdir_np(&actions, plots.c_str());
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    const std::string script = name + ".gp";
    char* argv[] = {const_cast<char*>("gnuplot"), const_cast<char*>(script.c_str()), nullptr};
    pid_t pid = 0;
    const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned == ENOENT) {
      out.warning = "gnuplot not found: plot data and scripts written to " + folder +
                    "/, no images (apt-get install gnuplot-nox)";
      return out;
    }
    if (spawned != 0) throw std::runtime_error("cannot start gnuplot: " + std::string(std::strerror(spawned)));
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    // gnuplot interrupted (Ctrl-C, kill): this process stops the same way, exit code 128 + signal.
    if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGHUP)) {
      std::signal(WTERMSIG(status), SIG_DFL);
      std::raise(WTERMSIG(status));
    }
    std::error_code ec;
    const bool drawn = WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::file_size(plots / (name + ".png"), ec) > 0 &&
                       !ec && fs::file_size(plots / (name + ".svg"), ec) > 0 && !ec;
    if (!drawn)
      throw std::runtime_error("gnuplot failed on " + (plots / script).string() +
                               (WIFEXITED(status) ? " (exit status " + std::to_string(WEXITSTATUS(status)) + ")"
                                                  : " (killed by signal " + std::to_string(WTERMSIG(status)) + ")") +
                               " or wrote an empty image (a full disk?)");
    out.images.push_back(folder + "/" + name + ".png");
  }
  return out;
}

}  // namespace dyadsim::analysis
