#pragma once
// The parameters of the peer system, read from the very LIGGGHTS inputs (in.settle,
// in.bench) that the benchmark runs, so that wetgran's side cannot drift from
// LIGGGHTS' side: the contact law's coefficients, the time step, gravity, the Verlet
// skin, the box, the wall positions and the shear drive.
#include <map>
#include <string>
#include <vector>

namespace wetgran::bench {

// The few commands of a LIGGGHTS input the benchmark needs, ${name} substituted:
//   variable NAME index|equal VALUE      -> number("NAME")
//   timestep DT                          -> number("timestep")
//   fix ID all property/global KEY ... V -> number("KEY")  (one atom type)
//   fix ID all gravity G vector ...      -> number("gravity")
//   fix ID all viscous GAMMA             -> number("viscous")
//   region NAME block x0 x1 y0 y1 z0 z1  -> region("NAME")  (INF as +-infinity)
class LiggghtsInput {
 public:
  explicit LiggghtsInput(const std::string& path);
  double number(const std::string& key) const;  // a missing key is an error naming the file
  bool has(const std::string& key) const;
  std::vector<double> region(const std::string& name) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<std::string, std::string> variables_;
  std::map<std::string, double> numbers_;
  std::map<std::string, std::vector<double>> regions_;
};

struct PeerParameters {
  // Contact law (pair_style gran model hooke/stiffness, absolute damping).
  double normalStiffness = 0;      // kn [N/m]
  double tangentialStiffness = 0;  // kt [N/m]
  double normalDamping = 0;        // gamman_abs [kg/s]
  double tangentialDamping = 0;    // gammat_abs [kg/s]
  double frictionCoefficient = 0;  // coefficientFriction
  double timeStep = 0;             // [s]
  double gravity = 0;              // [m/s^2], along -z
  double skin = 0;                 // neighbour skin [m]
  // Geometry and drive.
  double widthY = 0;               // Ly: walls at y = 0 and y = Ly [m]
  double splitY = 0;               // ys: bottom particles with y > ys move [m] (in.bench)
  double bottomLayerTop = 0;       // particles with z < this are the glued bottom [m] (in.bench)
  double shearVelocity = 0;        // U: along +x, of the moving bottom and the wall y = Ly
  // Liquid bridges (in.bench_wet): LIGGGHTS' easo/capillary/viscous parameters.
  bool wet = false;
  double surfaceTension = 0;        // [N/m]
  double contactAngle = 0;          // [rad]; LIGGGHTS takes it in radians
  double liquidContentPercent = 0;  // surfaceLiquidContentInitial: % of a particle's volume
};

// The bridge volume of two particles of radius R in LIGGGHTS' easo model:
// Vbond = 0.05 (V_i + V_j), V = content/100 4/3 pi R^3.
double peerBridgeVolume(const PeerParameters& p, double radius);

// The contact law, time step, gravity, skin and side walls, common to both inputs.
PeerParameters readContactAndBox(const LiggghtsInput& input);
// All of the above plus in.bench's drive and glued bottom.
PeerParameters readPeerParameters(const std::string& inBenchPath);

}  // namespace wetgran::bench
