#pragma once
// Turns a --device value into the acquisition thread's source: a serial path, tcp://HOST:PORT,
// "sim" (the built-in emulator on a pseudo-terminal, driven exactly like a real tracker), or a
// romscope recording (FILE.rsrec) replayed through the same door.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/acquisition/acquisition.h"
#include "core/joints/catalogue.h"
#include "core/sim/emulated_subject.h"
#include "core/sim/polaris_emulator.h"
#include "core/tracking/carrier.h"

namespace romscope::app {

struct DeviceSpec {
  std::string device;
  std::vector<std::string> tool_roms;
  // for "sim": the subject and its carriers
  Joint joint = Joint::Elbow;
  Side side = Side::Right;
  CarrierDefinition sim_proximal = ExamConfig::defaultProximalCarrier();
  CarrierDefinition sim_distal = ExamConfig::defaultDistalCarrier();
  // the one emulated subject of this seed (core/sim/emulated_subject.h): its carriers'
  // mounting and palpation errors are drawn from it too
  unsigned seed = 1;
  double misalign_deg = kEmulatedMisalignDeg;  // the carriers strapped on this far off the anatomy
  double reach_fraction = 0.9;                 // of the normal range, each direction (ExamConfig)
  std::optional<CarrierDefinition> sim_pointer;  // a pointer pivoting in a divot
  Eigen::Vector3d sim_pointer_tip_mm = Eigen::Vector3d::Zero();
  // the examiner calibrates with the pointer before the exam (ExamConfig::calibration_session;
  // without sim_pointer the default stylus, its tip at the origin)
  bool sim_calibration_session = false;
  double noise_mm = 0.25;
  double replay_speed = 1.0;
};

struct DeviceSource {
  AcquisitionThread::SourceFactory factory;
  std::unique_ptr<sim::EmulatorServer> emulator;  // owned for "sim"; stops last
  std::string description;
  bool replay = false;
};

DeviceSource openDevice(const DeviceSpec& spec);  // throws InputError / a device error
// What "sim" serves: the emulated subject of spec.seed (emulatedExam) with its pointer.
sim::EmulatorConfig emulatorConfigFor(const DeviceSpec& spec);
std::vector<std::string> splitList(const std::string& csv);

}  // namespace romscope::app
