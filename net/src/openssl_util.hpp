#pragma once
// Internal: OpenSSL objects owned by unique_ptr, the last OpenSSL error as text, and the
// identity written in one of our certificates. Never included by a public header.

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <memory>
#include <optional>
#include <string>

#include "teamtree/net/certs.hpp"

namespace teamtree::net::detail {

struct openssl_free {
  void operator()(X509* p) const { X509_free(p); }
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
  void operator()(BIO* p) const { BIO_free_all(p); }
  void operator()(X509_STORE* p) const { X509_STORE_free(p); }
  void operator()(X509_STORE_CTX* p) const { X509_STORE_CTX_free(p); }
  void operator()(X509_NAME* p) const { X509_NAME_free(p); }
  void operator()(GENERAL_NAMES* p) const { GENERAL_NAMES_free(p); }
  void operator()(BIGNUM* p) const { BN_free(p); }
  void operator()(ASN1_INTEGER* p) const { ASN1_INTEGER_free(p); }
};
template <class T>
using ossl_ptr = std::unique_ptr<T, openssl_free>;

/// The queued OpenSSL errors of this thread as one line (and the queue emptied).
inline std::string take_openssl_errors() {
  std::string s;
  while (unsigned long e = ERR_get_error()) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    s += (s.empty() ? "" : "; ") + std::string(buf);
  }
  return s.empty() ? "no detail from OpenSSL" : s;
}

/// The identity in a certificate of ours (subject O/OU/CN and SAN URI agreeing), or nothing.
std::optional<cert_identity> identity_of(X509* cert);

/// "O=…, OU=…, CN=…" of a certificate's subject, for messages.
std::string subject_of(X509* cert);

}  // namespace teamtree::net::detail
