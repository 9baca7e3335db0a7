#include "app/cli_command.h"

#include <utility>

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

}  // namespace romscope::app
