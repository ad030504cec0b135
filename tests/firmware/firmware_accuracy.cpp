// Float accuracy of every generated function of one robot, measured on emulated ARM. One source,
// built twice against firmware_kernels.cpp:
//
//   target (DYNGEN_FW_TARGET, float kernels, run under qemu-arm):
//       firmware_accuracy [STATES] > outputs.bin
//     draws STATES random states and writes, per state, the float inputs and the float outputs of
//     every function in raw binary (exact, and far faster under emulation than text);
//   host (DYNGEN_FW_SCALAR=double):
//       firmware_accuracy outputs.bin REPORT.md BOUND
//     re-evaluates every state in double at the very float inputs the target used (so only the
//     float evaluation is measured, not the rounding of the state to float), writes the
//     per-function errors as a Markdown table and fails when one exceeds BOUND.
//
// Per state and function the error is normwise over the function's outputs,
// max_i |f_i - d_i| / max_i |d_i| (f float, d double), the denominator floored at 1% of the
// function's full scale (kFloor below says why): elementwise relative errors mean nothing for the
// many entries that are zero or nearly so. The worst over all states is what the bound limits.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "firmware_kernels.hpp"

#include DYNGEN_MODEL_HEADER

namespace model = dyngen_models::DYNGEN_MODEL_NAMESPACE;

namespace {

typedef dyngen_fw_scalar S;
constexpr int kDof = model::kDof;
// base_parameters reads the standard parameter vector; kParams is it when the header has numeric
// parameters (the only kind in generated/).
static_assert(model::kNumParams == model::kNumStandardParams, "numeric-parameter headers only");

constexpr std::uint32_t kMagic = 0x57465944u;  // "DYFW", little-endian on both ends
constexpr int kDefaultStates = 2000;
constexpr double kPi = 3.14159265358979323846;

struct Function {
  const char* name;
  int outputs;
};

constexpr int kMatrix = kDof * kDof;
constexpr int kRegressor = kDof * model::kNumStandardParams;
constexpr int kBaseRegressor = kDof * model::kNumBaseParams;

const Function kFunctions[] = {
    {"forward_kinematics", 16},
    {"jacobian", 6 * kDof},
    {"jacobian_dot_qd", 6},
    {"mass_matrix", kMatrix},
    {"coriolis_matrix", kMatrix},
    {"gravity", kDof},
    {"friction", kDof},
    {"inverse_dynamics", kDof},
    {"coriolis_vector", kDof},
    {"nonlinear_effects", kDof},
    {"mass_matrix_and_nonlinear_effects", kMatrix + kDof},
    {"regressor", kRegressor},
    {"base_regressor", kBaseRegressor},
    {"base_parameters", model::kNumBaseParams},
    {"kinetic_energy", 1},
    {"potential_energy", 1},
    {"forward_dynamics", kDof},
    {"inverse_mass_matrix", kMatrix},
    {"mass_matrix_factor", kMatrix + kDof},
    {"mass_matrix_solve", kDof},
    {"inverse_dynamics_derivatives", 2 * kMatrix},
    {"forward_dynamics_derivatives", 3 * kMatrix},
    {"controller_terms", 16 + 6 * kDof + kMatrix + kDof},
    {"operational_space_terms", 16 + 6 * kDof + kMatrix + kDof},
    {"jacobian_dot", 6 * kDof},
    {"trig_cycle", 6 * kDof + kDof},
};
constexpr int kNumFunctions = sizeof(kFunctions) / sizeof(kFunctions[0]);

int total_outputs() {
  int total = 0;
  for (int f = 0; f < kNumFunctions; ++f) total += kFunctions[f].outputs;
  return total;
}

/// Every function at one state, the outputs concatenated in kFunctions' order.
void evaluate(const S* q, const S* qd, const S* qdd, const S* params, S* out) {
  int f = 0;
  dyngen_fw_forward_kinematics(q, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_jacobian(q, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_jacobian_dot_qd(q, qd, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_mass_matrix(q, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_coriolis_matrix(q, qd, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_gravity(q, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_friction(qd, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_inverse_dynamics(q, qd, qdd, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_coriolis_vector(q, qd, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_nonlinear_effects(q, qd, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_mass_matrix_and_nonlinear_effects(q, qd, out, out + kMatrix);
  out += kFunctions[f++].outputs;
  dyngen_fw_regressor(q, qd, qdd, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_base_regressor(q, qd, qdd, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_base_parameters(params, out);
  out += kFunctions[f++].outputs;
  out[0] = dyngen_fw_kinetic_energy(q, qd);
  out += kFunctions[f++].outputs;
  out[0] = dyngen_fw_potential_energy(q);
  out += kFunctions[f++].outputs;
  dyngen_fw_forward_dynamics(q, qd, qdd, out);  // the state's qdd as the torques
  out += kFunctions[f++].outputs;
  dyngen_fw_inverse_mass_matrix(q, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_mass_matrix_factor(q, out, out + kMatrix);
  const S* L = out;
  const S* D = out + kMatrix;
  out += kFunctions[f++].outputs;
  dyngen_fw_mass_matrix_solve(L, D, qdd, out);  // B^-1 qdd from the factor just written
  out += kFunctions[f++].outputs;
  dyngen_fw_inverse_dynamics_derivatives(q, qd, qdd, out, out + kMatrix);
  out += kFunctions[f++].outputs;
  dyngen_fw_forward_dynamics_derivatives(q, qd, qdd, out, out + kMatrix, out + 2 * kMatrix);
  out += kFunctions[f++].outputs;
  for (int fused = 0; fused < 2; ++fused) {
    S* pose = out;
    S* J = pose + 16;
    S* B = J + 6 * kDof;
    S* h = B + kMatrix;
    if (fused == 0) {
      dyngen_fw_controller_terms(q, qd, pose, J, B, h);
    } else {
      dyngen_fw_operational_space_terms(q, qd, pose, J, B, h);
    }
    out += kFunctions[f++].outputs;
  }
  dyngen_fw_jacobian_dot(q, qd, out);
  out += kFunctions[f++].outputs;
  dyngen_fw_trig_cycle(q, qd, qdd, out, out + 6 * kDof);
}

/// splitmix64: integer arithmetic only, so host and target draw the same bits; the mapping to
/// [lo, hi) is exact up to its final rounding, which IEEE makes the same on both (this file is
/// compiled with -ffp-contract=off so that no fused multiply-add changes it).
struct Random {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) {
    const double unit = static_cast<double>(next() >> 11) / 9007199254740992.0;  // [0, 1), 2^-53
    return lo + (hi - lo) * unit;
  }
};

/// One state as the firmware would see it: q in [-pi, pi], qd and qdd in [-2, 2], in float.
void draw_state(Random& random, float* inputs) {
  for (int i = 0; i < kDof; ++i) inputs[i] = static_cast<float>(random.uniform(-kPi, kPi));
  for (int i = kDof; i < 3 * kDof; ++i) inputs[i] = static_cast<float>(random.uniform(-2, 2));
}

const std::uint64_t kSeed = 20240611u;

#ifdef DYNGEN_FW_TARGET

static_assert(sizeof(S) == sizeof(float), "the target build evaluates in float");

bool write(const void* data, std::size_t bytes) {
  return std::fwrite(data, 1, bytes, stdout) == bytes;
}

int run(int argc, char** argv) {
  const int states = argc > 1 ? std::atoi(argv[1]) : kDefaultStates;
  const std::uint32_t header[4] = {kMagic, static_cast<std::uint32_t>(kDof),
                                   static_cast<std::uint32_t>(states),
                                   static_cast<std::uint32_t>(total_outputs())};
  bool ok = states > 0 && write(header, sizeof(header));
  S params[model::kNumStandardParams];
  for (int i = 0; i < model::kNumStandardParams; ++i) params[i] = S(model::kParams[i]);
  std::vector<float> inputs(3 * kDof), outputs(static_cast<std::size_t>(total_outputs()));
  Random random = {kSeed};
  for (int s = 0; ok && s < states; ++s) {
    draw_state(random, inputs.data());
    evaluate(&inputs[0], &inputs[kDof], &inputs[2 * kDof], params, outputs.data());
    ok = write(inputs.data(), inputs.size() * sizeof(float)) &&
         write(outputs.data(), outputs.size() * sizeof(float));
  }
  if (!ok || std::fflush(stdout) != 0) {
    std::fprintf(stderr, "firmware_accuracy: cannot write the outputs\n");
    return 1;
  }
  return 0;
}

#else  // host: the double reference and the comparison

static_assert(sizeof(S) == sizeof(double), "the host build is the double reference");

// The error of an output is relative to the output's own size at that state, but to no less than
// this fraction of its full scale over the sample. An output that is far below its full scale is
// a difference of much larger terms (potential energy or gravity torque passing through zero),
// float's absolute error is that of those terms, and relative to the small difference it grows
// without bound as a state comes closer to the zero: planar2's potential energy, 784.8 s1 + ...,
// is 0.1 J at one of 2000 states, with an error of 1.4e-5 J, under half an ulp of 784.8.
// Relative to 1% of full scale instead, such a state counts like any other.
constexpr double kFloor = 1e-2;

bool read(std::FILE* file, void* data, std::size_t bytes) {
  return std::fread(data, 1, bytes, file) == bytes;
}

/// One function's comparison over all states.
struct Errors {
  std::vector<double> difference;  // per state, max_i |f_i - d_i|
  std::vector<double> scale;       // per state, max_i |d_i|
};

int run(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: firmware_accuracy OUTPUTS.bin REPORT.md BOUND\n");
    return 2;
  }
  const double bound = std::atof(argv[3]);
  std::FILE* in = std::fopen(argv[1], "rb");
  std::uint32_t header[4];
  if (!in || !read(in, header, sizeof(header)) || header[0] != kMagic ||
      header[1] != static_cast<std::uint32_t>(kDof) ||
      header[3] != static_cast<std::uint32_t>(total_outputs())) {
    std::fprintf(stderr, "firmware_accuracy: %s is not the target's output for %s\n", argv[1],
                 model::kRobotName);
    return 2;
  }
  const int states = static_cast<int>(header[2]);
  if (states <= 0) {
    std::fprintf(stderr, "firmware_accuracy: %s has no states\n", argv[1]);
    return 2;
  }
  const int total = total_outputs();
  S params[model::kNumStandardParams];  // the float parameters the target used, exactly
  for (int i = 0; i < model::kNumStandardParams; ++i) {
    params[i] = static_cast<float>(model::kParams[i]);
  }
  std::vector<float> inputs(3 * kDof), expected_inputs(3 * kDof), target(total);
  std::vector<double> state(3 * kDof), reference(total);
  std::vector<Errors> errors(kNumFunctions);
  Random random = {kSeed};
  for (int s = 0; s < states; ++s) {
    if (!read(in, inputs.data(), inputs.size() * sizeof(float)) ||
        !read(in, target.data(), target.size() * sizeof(float))) {
      std::fprintf(stderr, "firmware_accuracy: %s ends at state %d of %d\n", argv[1], s, states);
      return 2;
    }
    draw_state(random, expected_inputs.data());
    if (std::memcmp(inputs.data(), expected_inputs.data(), inputs.size() * sizeof(float)) != 0) {
      std::fprintf(stderr, "firmware_accuracy: the target drew another state %d than the host\n",
                   s);
      return 2;
    }
    for (int i = 0; i < 3 * kDof; ++i) state[i] = inputs[i];
    evaluate(&state[0], &state[kDof], &state[2 * kDof], params, reference.data());
    int offset = 0;
    for (int f = 0; f < kNumFunctions; ++f) {
      double scale = 0, difference = 0;
      for (int i = offset; i < offset + kFunctions[f].outputs; ++i) {
        scale = std::max(scale, std::fabs(reference[i]));
        // A NaN or infinity from the target is an infinite error (max would drop a NaN).
        const double d = std::isfinite(target[i]) ? std::fabs(target[i] - reference[i]) : HUGE_VAL;
        difference = std::max(difference, d);
      }
      offset += kFunctions[f].outputs;
      errors[f].difference.push_back(difference);
      errors[f].scale.push_back(scale);
    }
  }
  std::fclose(in);

  std::FILE* md = std::fopen(argv[2], "w");
  if (!md) {
    std::fprintf(stderr, "firmware_accuracy: cannot write %s\n", argv[2]);
    return 2;
  }
  std::fprintf(md,
               "#### %s: float on emulated ARM against double\n\n"
               "%d random states (q in [-pi, pi], qd and qdd in [-2, 2]). Per state and "
               "function: max_i |f_i - d_i| / max(max_i |d_i|, %g full scale), full scale the "
               "largest max_i |d_i| over the states; bound %.3g. The last column has no floor: "
               "where it is larger, the output passed near zero as a difference of much larger "
               "terms, and float's absolute error stayed that of the terms.\n\n"
               "| function | outputs | worst | median | full scale | worst, no floor |\n"
               "| --- | ---: | ---: | ---: | ---: | ---: |\n",
               model::kRobotName, states, kFloor, bound);
  int failures = 0;
  for (int f = 0; f < kNumFunctions; ++f) {
    const Errors& e = errors[f];
    double full_scale = 0;
    for (int s = 0; s < states; ++s) full_scale = std::max(full_scale, e.scale[s]);
    // Each state's error relative to its own scale, or to the floor if that is larger. Exact
    // agreement is no error, even where the reference is zero throughout (structural zeros, the
    // friction of a robot without friction).
    std::vector<double> all(static_cast<std::size_t>(states));
    double worst = 0, worst_no_floor = 0;
    int worst_state = 0;
    for (int s = 0; s < states; ++s) {
      const double d = e.difference[s];
      const double floored = d == 0 ? 0 : d / std::max(e.scale[s], kFloor * full_scale);
      const double unfloored = d == 0 ? 0 : d / e.scale[s];
      all[s] = floored;
      if (!(floored <= worst)) {  // a NaN counts as the worst too
        worst = floored;
        worst_state = s;
      }
      worst_no_floor = std::max(worst_no_floor, unfloored);
    }
    std::nth_element(all.begin(), all.begin() + states / 2, all.end());
    const double median = all[states / 2];
    const bool fails = !(worst <= bound);
    failures += fails;
    std::fprintf(md, "| %s%s | %d | %.2e | %.2e | %.3g | %.2e |\n", kFunctions[f].name,
                 fails ? " (over the bound)" : "", kFunctions[f].outputs, worst, median, full_scale,
                 worst_no_floor);
    std::printf(
        "%-34s outputs %4d  worst %.2e (state %d, max|d| %.3g)  median %.2e  full scale %.3g  "
        "no floor %.2e%s\n",
        kFunctions[f].name, kFunctions[f].outputs, worst, worst_state, e.scale[worst_state], median,
        full_scale, worst_no_floor, fails ? "  OVER THE BOUND" : "");
  }
  std::fprintf(md, "\n");
  std::fclose(md);
  if (failures > 0) {
    std::printf("%s: %d function(s) exceed the bound %.3g on the normwise relative error\n",
                model::kRobotName, failures, bound);
    return 1;
  }
  return 0;
}

#endif

}  // namespace

int main(int argc, char** argv) { return run(argc, argv); }
