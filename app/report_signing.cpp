#include "app/report_signing.h"

#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include "core/sign/store_key.h"

namespace romscope::app {
namespace {

// Asked on /dev/tty (not standard input, which may carry data) with echo off.
std::string askPassword(const std::string& path) {
  const int tty = open("/dev/tty", O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (tty < 0)
    throw sign::SigningError(path + ": no terminal to ask its password on; set " +
                             "ROMSCOPE_SIGN_PASSWORD");
  const std::string prompt = "Password for " + path + ": ";
  (void)!write(tty, prompt.data(), prompt.size());
  termios saved{};
  const bool have_termios = tcgetattr(tty, &saved) == 0;
  if (have_termios) {
    termios quiet = saved;
    quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
    tcsetattr(tty, TCSAFLUSH, &quiet);
  }
  std::string password;
  char c = 0;
  while (read(tty, &c, 1) == 1 && c != '\n' && c != '\r') password += c;
  if (have_termios) tcsetattr(tty, TCSAFLUSH, &saved);
  (void)!write(tty, "\n", 1);
  close(tty);
  return password;
}

}  // namespace

sign::SigningKey reportSigningKey(const std::string& sign_key_option, const StoreLocation& store) {
  if (sign_key_option.empty())
    return sign::SigningKey::storeKey(sign::storeKeyPath(store), sign::storeKeyName(store));
  const char* env = std::getenv("ROMSCOPE_SIGN_PASSWORD");
  return sign::SigningKey::fromPkcs12(sign_key_option,
                                      env ? std::string(env) : askPassword(sign_key_option));
}

}  // namespace romscope::app
