// dyngen-plot: the velocity (or force) manipulability ellipses of a planar n-link arm along a
// straight line in joint space, as an SVG drawing (like the two-link planar arm's velocity and
// force manipulability ellipses in Siciliano et al., *Robotics*, Sec. 3.9).
//
//   dyngen-plot --links 1,1 --from 0,0.3 --to 1.5,2.5 --steps 7 [--force] [--scale 0.2] -o out.svg
//
// Exit status: 0 on success, 2 on bad arguments (message on stderr, nothing written), 1 if the
// output cannot be written. The file is written to a temporary next to it and renamed into place,
// so that it is either complete or untouched.
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dyngen/ellipse_svg.hpp"

namespace {

constexpr const char* kUsage =
    "usage: dyngen-plot --links A1,A2,... --from Q1,Q2,... --to Q1,Q2,... [--steps N] [--force]\n"
    "                   [--scale S] -o FILE.svg\n"
    "\n"
    "Draws the velocity (or, with --force, force) manipulability ellipses of a planar arm with\n"
    "the given link lengths (m) at N configurations evenly spaced on the straight joint-space "
    "line\n"
    "from --from to --to (rad, one value per link), as SVG.\n"
    "\n"
    "  --links    link lengths a_i > 0, comma-separated\n"
    "  --from     first configuration\n"
    "  --to       last configuration\n"
    "  --steps    number of configurations, >= 1 (default 7; 1 draws --from only)\n"
    "  --force    force ellipses (semi-axes 1/sigma) instead of velocity ellipses (sigma)\n"
    "  --scale    drawn metres per unit of semi-axis (default 0.2)\n"
    "  -o FILE    the SVG file to write (replaced atomically)\n"
    "  -h, --help this text\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double parse_number(const std::string& text, const std::string& option) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || !std::isfinite(value))
    throw UsageError(option + ": '" + text + "' is not a finite number");
  return value;
}

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) values.push_back(parse_number(item, option));
  if (text.empty() || text.back() == ',')
    throw UsageError(option + ": expected comma-separated numbers, got '" + text + "'");
  return values;
}

struct Arguments {
  std::vector<double> links, from, to;
  int steps = 7;
  dyngen::EllipsePlotOptions options;
  std::string output;
  bool help = false;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  bool has_links = false, has_from = false, has_to = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "-h" || arg == "--help") {
      a.help = true;
    } else if (arg == "--links") {
      a.links = parse_list(value(), arg);
      has_links = true;
    } else if (arg == "--from") {
      a.from = parse_list(value(), arg);
      has_from = true;
    } else if (arg == "--to") {
      a.to = parse_list(value(), arg);
      has_to = true;
    } else if (arg == "--steps") {
      const std::string text = value();
      const double steps = parse_number(text, arg);
      if (steps < 1 || steps > 10000 || steps != std::floor(steps))
        throw UsageError("--steps: '" + text + "' is not an integer in 1..10000");
      a.steps = static_cast<int>(steps);
    } else if (arg == "--force") {
      a.options.kind = dyngen::EllipseKind::kForce;
    } else if (arg == "--scale") {
      const std::string text = value();
      a.options.scale = parse_number(text, arg);
      if (!(a.options.scale > 0)) throw UsageError("--scale: must be positive, got '" + text + "'");
    } else if (arg == "-o" || arg == "--output") {
      a.output = value();
      if (a.output.empty()) throw UsageError(arg + ": empty file name");
    } else {
      throw UsageError("unknown argument '" + arg + "'");
    }
  }
  if (a.help) return a;
  if (!has_links) throw UsageError("missing --links");
  if (!has_from) throw UsageError("missing --from");
  if (!has_to) throw UsageError("missing --to");
  if (a.output.empty()) throw UsageError("missing -o FILE");
  for (double length : a.links)
    if (!(length > 0)) throw UsageError("--links: lengths must be positive");
  if (a.from.size() != a.links.size() || a.to.size() != a.links.size())
    throw UsageError("--from and --to need one value per link (" + std::to_string(a.links.size()) +
                     ")");
  return a;
}

/// Writes text to a temporary next to `target`, then renames it into place.
void write_atomically(const std::filesystem::path& target, const std::string& text) {
  const std::filesystem::path directory =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  const std::filesystem::path temporary =
      directory / ("." + target.filename().string() + ".tmp." + std::to_string(getpid()));
  std::error_code error;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::filesystem::remove(temporary, error);
      throw std::runtime_error("cannot write " + target.string());
    }
  }
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot move the output into place as " + target.string());
  }
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  try {
    args = parse(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "dyngen-plot: error: " << e.what() << "\n" << kUsage;
    return 2;
  }
  if (args.help) {
    std::cout << kUsage;
    return 0;
  }
  try {
    const dyngen::Chain chain = dyngen::planar_arm_chain(args.links);
    const int n = chain.dof();
    const Eigen::Map<const Eigen::VectorXd> from(args.from.data(), n), to(args.to.data(), n);
    std::vector<Eigen::VectorXd> configurations;
    for (int k = 0; k < args.steps; ++k) {
      const double t = args.steps == 1 ? 0.0 : static_cast<double>(k) / (args.steps - 1);
      configurations.push_back(from + t * (to - from));
    }
    std::ostringstream svg;
    dyngen::write_ellipses_svg(svg, chain, configurations, args.options);
    write_atomically(args.output, svg.str());
  } catch (const std::invalid_argument& e) {
    std::cerr << "dyngen-plot: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dyngen-plot: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
