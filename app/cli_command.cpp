#include "app/cli_command.h"

#include <utility>

#include "app/number_checks.h"

namespace romscope::app {

void CommandTable::add(CLI::App* app, std::string name, std::function<int()> run) {
  commands_.push_back({app, std::move(name), std::move(run)});
}

void CommandTable::setDefault(std::function<int()> run) {
  default_.run = std::move(run);
}

const Command& CommandTable::chosen() const {
  for (const Command& c : commands_)
    if (c.app != nullptr && c.app->parsed()) return c;
  return default_;
}

CLI::Option* addDeviceOption(CLI::App* command, std::string* device, const std::string& help) {
  return command->add_option("--device", *device, help)->required();
}

CLI::Option* addSeedOption(CLI::App* command, unsigned* seed, const std::string& help) {
  return command->add_option("--seed", *seed, help)->check(finiteIn(0, 4294967295));
}

CLI::Option* addNoiseOption(CLI::App* command, double* noise_mm, const std::string& help) {
  return command->add_option("--noise-mm", *noise_mm, help)->check(finiteIn(0, 10, "mm"));
}

CLI::Option* addNoiseOption(CLI::App* command, std::optional<double>* noise_mm,
                            const std::string& help) {
  return command->add_option("--noise-mm", *noise_mm, help)->check(finiteIn(0, 10, "mm"));
}

CLI::Option* addReplaySpeedOption(CLI::App* command, double* speed, const std::string& help) {
  return command->add_option("--replay-speed", *speed, help)->check(finiteIn(0, 1000));
}

}  // namespace romscope::app
