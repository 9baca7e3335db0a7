# Signed reports: OpenSSL's CMS (Debian's libssl-dev, found in third_party/) over a PDF's byte
# ranges.
romscope_library(sign
  SOURCES signing_key.cpp pdf_structure.cpp pdf_signature.cpp store_key.cpp
  DEPS romscope::error romscope::io romscope::records
  PRIVATE_DEPS OpenSSL::Crypto)
