#pragma once
// The key a report is signed with: the institution's PKCS#12 (`--sign-key FILE.p12`, its
// password from $ROMSCOPE_SIGN_PASSWORD, else asked on the terminal without echo), or the
// store's own key, made on first use (core/sign/store_key.h).
#include <string>

#include "core/records/store.h"
#include "core/sign/signing_key.h"

namespace romscope::app {

sign::SigningKey reportSigningKey(const std::string& sign_key_option, const StoreLocation& store);

}  // namespace romscope::app
