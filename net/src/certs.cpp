#include "teamtree/net/certs.hpp"

#include <fcntl.h>
#include <openssl/bn.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "openssl_util.hpp"

namespace teamtree::net {

namespace fs = std::filesystem;
using detail::ossl_ptr;

namespace {

constexpr const char* ca_unit = "teamtree CA";

// Team names are free text: percent-encoded in the SAN URI (unreserved characters stay).
std::string pct_encode(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string san_uri(const cert_identity& who) {
  std::string u = "teamtree:" + pct_encode(who.team);
  return who.role == "world" ? u + "/world" : u + "/robot/" + who.id;
}

std::string name_entry(X509_NAME* name, int nid) {
  int i = X509_NAME_get_index_by_NID(name, nid, -1);
  if (i < 0) return {};
  ASN1_STRING* d = X509_NAME_ENTRY_get_data(X509_NAME_get_entry(name, i));
  unsigned char* utf8 = nullptr;
  int n = ASN1_STRING_to_UTF8(&utf8, d);
  if (n < 0) return {};
  std::string s(reinterpret_cast<char*>(utf8), static_cast<size_t>(n));
  OPENSSL_free(utf8);
  return s;
}

std::string read_file(const fs::path& p, std::string& error) {
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    std::error_code ec;
    error = p.string() + (fs::exists(p, ec) ? ": cannot be read (permissions?)" : ": no such file");
    return {};
  }
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ossl_ptr<X509> parse_cert(const std::string& pem) {
  ossl_ptr<BIO> bio(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
  return ossl_ptr<X509>(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
}

ossl_ptr<EVP_PKEY> parse_key(const std::string& pem) {
  ossl_ptr<BIO> bio(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
  return ossl_ptr<EVP_PKEY>(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
}

std::string to_pem(X509* cert) {
  ossl_ptr<BIO> bio(BIO_new(BIO_s_mem()));
  PEM_write_bio_X509(bio.get(), cert);
  char* data = nullptr;
  long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

std::string to_pem(EVP_PKEY* key) {
  ossl_ptr<BIO> bio(BIO_new(BIO_s_mem()));
  PEM_write_bio_PrivateKey(bio.get(), key, nullptr, nullptr, 0, nullptr, nullptr);
  char* data = nullptr;
  long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

// Written whole under a temporary name, then renamed: a reader never sees half a file.
void write_file(const fs::path& p, const std::string& data, mode_t mode) {
  fs::path tmp = p;
  tmp += ".tmp-" + std::to_string(::getpid());
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, mode);
  if (fd < 0) throw certs_error(p.string() + ": cannot write: " + std::strerror(errno));
  bool ok = ::fchmod(fd, mode) == 0;
  for (size_t off = 0; ok && off < data.size();) {
    ssize_t n = ::write(fd, data.data() + off, data.size() - off);
    ok = n > 0;
    off += n > 0 ? static_cast<size_t>(n) : 0;
  }
  ok = ::fsync(fd) == 0 && ok;
  ok = ::close(fd) == 0 && ok;
  if (!ok || ::rename(tmp.c_str(), p.c_str()) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    throw certs_error(p.string() + ": cannot write: " + std::strerror(e));
  }
}

ossl_ptr<EVP_PKEY> new_key() {
  ossl_ptr<EVP_PKEY> k(EVP_EC_gen("P-256"));
  if (!k) throw certs_error("cannot make a key: " + detail::take_openssl_errors());
  return k;
}

void add_ext(X509* cert, X509* issuer, int nid, const std::string& value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value.c_str());
  if (!ext || !X509_add_ext(cert, ext, -1)) {
    X509_EXTENSION_free(ext);
    throw certs_error("cannot add certificate extension " + value + ": " + detail::take_openssl_errors());
  }
  X509_EXTENSION_free(ext);
}

// A certificate for `who` with `key`'s public half, signed by `issuer_key` (issuer == nullptr: by
// itself, a CA).
ossl_ptr<X509> new_cert(const cert_identity& who, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuer_key) {
  ossl_ptr<X509> c(X509_new());
  X509_set_version(c.get(), 2);
  ossl_ptr<BIGNUM> serial(BN_new());
  BN_rand(serial.get(), 127, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY);
  BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(c.get()));
  X509_gmtime_adj(X509_getm_notBefore(c.get()), -3600);  // clocks of a team differ a little
  X509_time_adj_ex(X509_getm_notAfter(c.get()), cert_validity_days, 0, nullptr);
  X509_set_pubkey(c.get(), key);
  X509_NAME* name = X509_get_subject_name(c.get());
  auto put = [&](const char* field, const std::string& v) {
    X509_NAME_add_entry_by_txt(name, field, MBSTRING_UTF8, reinterpret_cast<const unsigned char*>(v.c_str()),
                               -1, -1, 0);
  };
  bool ca = who.role == "ca";
  put("O", who.team);
  put("OU", ca ? ca_unit : who.role);
  put("CN", ca ? "teamtree CA of team " + who.team : who.id);
  X509_set_issuer_name(c.get(), issuer ? X509_get_subject_name(issuer) : name);
  X509* iss = issuer ? issuer : c.get();
  if (ca) {
    add_ext(c.get(), iss, NID_basic_constraints, "critical,CA:TRUE,pathlen:0");
    add_ext(c.get(), iss, NID_key_usage, "critical,keyCertSign,cRLSign");
    add_ext(c.get(), iss, NID_subject_key_identifier, "hash");
  } else {
    add_ext(c.get(), iss, NID_basic_constraints, "critical,CA:FALSE");
    add_ext(c.get(), iss, NID_key_usage, "critical,digitalSignature");
    add_ext(c.get(), iss, NID_ext_key_usage, "serverAuth,clientAuth");  // each process is both
    add_ext(c.get(), iss, NID_subject_key_identifier, "hash");
    add_ext(c.get(), iss, NID_authority_key_identifier, "keyid:always");
    add_ext(c.get(), iss, NID_subject_alt_name, "URI:" + san_uri(who));
  }
  if (X509_sign(c.get(), issuer_key, EVP_sha256()) <= 0)
    throw certs_error("cannot sign a certificate: " + detail::take_openssl_errors());
  return c;
}

// Locks the directory for as long as it lives: two launches of one team make one CA.
class dir_lock {
 public:
  explicit dir_lock(const fs::path& dir) : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0)
      throw certs_error(dir.string() + ": cannot lock: " + std::strerror(errno));
  }
  ~dir_lock() { ::close(fd_); }
  dir_lock(const dir_lock&) = delete;
  dir_lock& operator=(const dir_lock&) = delete;

 private:
  int fd_;
};

std::string verify_against(X509* ca, X509* cert) {
  ossl_ptr<X509_STORE> store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  ossl_ptr<X509_STORE_CTX> ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr);
  if (X509_verify_cert(ctx.get()) == 1) return {};
  return X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get()));
}

}  // namespace

namespace detail {

std::string subject_of(X509* cert) {
  X509_NAME* n = X509_get_subject_name(cert);
  return "O=" + name_entry(n, NID_organizationName) + ", OU=" + name_entry(n, NID_organizationalUnitName) +
         ", CN=" + name_entry(n, NID_commonName);
}

std::optional<cert_identity> identity_of(X509* cert) {
  if (!cert) return std::nullopt;
  X509_NAME* n = X509_get_subject_name(cert);
  cert_identity who{name_entry(n, NID_organizationName), name_entry(n, NID_organizationalUnitName),
                    name_entry(n, NID_commonName)};
  if (who.role == ca_unit) {
    if (X509_check_ca(cert) == 0) return std::nullopt;
    return cert_identity{who.team, "ca", "ca"};
  }
  if (who.role != "robot" && who.role != "world") return std::nullopt;
  if (who.role == "world" && who.id != "world") return std::nullopt;
  // The SAN must say the same.
  ossl_ptr<GENERAL_NAMES> sans(
      static_cast<GENERAL_NAMES*>(X509_get_ext_d2i(cert, NID_subject_alt_name, nullptr, nullptr)));
  bool agreed = false;
  for (int i = 0; sans && i < sk_GENERAL_NAME_num(sans.get()); ++i) {
    const GENERAL_NAME* g = sk_GENERAL_NAME_value(sans.get(), i);
    if (g->type != GEN_URI) continue;
    const ASN1_STRING* s = g->d.uniformResourceIdentifier;
    std::string uri(reinterpret_cast<const char*>(ASN1_STRING_get0_data(s)),
                    static_cast<size_t>(ASN1_STRING_length(s)));
    agreed = agreed || uri == san_uri(who);
  }
  if (!agreed) return std::nullopt;
  return who;
}

}  // namespace detail

std::string cert_identity::describe() const {
  if (role == "world") return "the world of team '" + team + "'";
  if (role == "ca") return "the CA of team '" + team + "'";
  return "robot '" + id + "' of team '" + team + "'";
}

fs::path ca_cert_path(const fs::path& dir) {
  return dir / "ca.crt";
}
fs::path ca_key_path(const fs::path& dir) {
  return dir / "ca.key";
}

cert_files files_for(const fs::path& dir, const cert_identity& who) {
  std::string stem = who.role == "world" ? "world" : "robot-" + who.id;
  return {dir / (stem + ".crt"), dir / (stem + ".key")};
}

fs::path default_certs_dir(const std::string& team_file) {
  fs::path p(team_file);
  return p.parent_path() / (p.stem().string() + ".certs");
}

std::optional<cert_identity> read_identity(const std::string& pem) {
  auto c = parse_cert(pem);
  ERR_clear_error();
  return detail::identity_of(c.get());
}

std::string check_cert_files(const fs::path& ca_path, const cert_files& files, const cert_identity& who) {
  std::string error;
  std::string ca_pem = read_file(ca_path, error);
  if (!error.empty()) return error;
  std::string cert_pem = read_file(files.cert, error);
  if (!error.empty()) return error;
  std::string key_pem = read_file(files.key, error);
  if (!error.empty()) return error;
  auto ca = parse_cert(ca_pem);
  auto cert = parse_cert(cert_pem);
  auto key = parse_key(key_pem);
  ERR_clear_error();
  if (!ca) return ca_path.string() + ": not a PEM certificate";
  if (!cert) return files.cert.string() + ": not a PEM certificate";
  if (!key) return files.key.string() + ": not a PEM private key (an encrypted key is not supported)";
  auto ca_who = detail::identity_of(ca.get());
  if (!ca_who || ca_who->role != "ca")
    return ca_path.string() + ": not the CA certificate of a teamtree team";
  if (ca_who->team != who.team)
    return ca_path.string() + ": the CA of team '" + ca_who->team + "', not of team '" + who.team + "'";
  auto v = verify_against(ca.get(), cert.get());
  if (!v.empty()) return files.cert.string() + ": not valid with the CA " + ca_path.string() + ": " + v;
  auto cert_who = detail::identity_of(cert.get());
  if (!cert_who)
    return files.cert.string() + ": not a teamtree certificate (" + detail::subject_of(cert.get()) + ")";
  if (*cert_who != who)
    return files.cert.string() + ": the certificate of " + cert_who->describe() + ", not of " +
           who.describe();
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    ERR_clear_error();
    return files.key.string() + ": not the key of " + files.cert.string();
  }
  return {};
}

certs_made make_team_certs(const fs::path& dir, const std::string& team,
                           const std::vector<std::string>& robot_ids, bool force) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) throw certs_error(dir.string() + ": cannot create: " + ec.message());
    fs::permissions(dir, fs::perms::owner_all, ec);  // it holds keys
  }
  dir_lock lock(dir);
  certs_made out;
  std::vector<cert_identity> needed{cert_identity::world(team)};
  for (const auto& id : robot_ids) needed.push_back(cert_identity::robot(team, id));

  // The CA: this team's, from the directory, unless forced anew.
  const cert_identity ca_who{team, "ca", "ca"};
  ossl_ptr<X509> ca;
  ossl_ptr<EVP_PKEY> ca_key;
  std::string ca_trouble;  // why the CA in the directory cannot sign (made anew only if forced)
  bool have_ca = false;
  if (!force && fs::exists(ca_cert_path(dir), ec)) {
    std::string err;
    ca = parse_cert(read_file(ca_cert_path(dir), err));
    ERR_clear_error();
    auto who = detail::identity_of(ca.get());
    if (!who || who->role != "ca")
      throw certs_error(ca_cert_path(dir).string() +
                        ": not a teamtree CA certificate; --force makes a new CA");
    if (who->team != team)
      throw certs_error(dir.string() + " holds the CA of team '" + who->team + "', not of team '" + team +
                        "': use another directory, or --force to replace it (and every certificate)");
    have_ca = true;
    std::string kerr;
    std::string key_pem =
        fs::exists(ca_key_path(dir), ec) ? read_file(ca_key_path(dir), kerr) : std::string();
    if (!key_pem.empty()) ca_key = parse_key(key_pem);
    ERR_clear_error();
    if (!ca_key || X509_check_private_key(ca.get(), ca_key.get()) != 1) {
      ERR_clear_error();
      ca_key.reset();
      ca_trouble = ca_key_path(dir).string() + " is missing or not the key of ca.crt";
    }
  }
  if (!have_ca) {
    ca_key = new_key();
    ca = new_cert(ca_who, ca_key.get(), nullptr, ca_key.get());
    write_file(ca_key_path(dir), to_pem(ca_key.get()), 0600);
    write_file(ca_cert_path(dir), to_pem(ca.get()), 0644);
    out.made.insert(out.made.end(), {"ca.crt", "ca.key"});
  } else {
    out.kept.push_back("ca.crt");
    if (ca_key) out.kept.push_back("ca.key");
  }

  for (const auto& who : needed) {
    auto files = files_for(dir, who);
    if (have_ca && check_cert_files(ca_cert_path(dir), files, who).empty()) {
      out.kept.insert(out.kept.end(), {files.cert.filename().string(), files.key.filename().string()});
      continue;
    }
    if (!ca_key)
      throw certs_error("cannot make a certificate for " + who.describe() + ": " + ca_trouble +
                        "; --force makes a new CA (and every certificate)");
    auto key = new_key();
    auto cert = new_cert(who, key.get(), ca.get(), ca_key.get());
    write_file(files.key, to_pem(key.get()), 0600);
    write_file(files.cert, to_pem(cert.get()), 0644);
    out.made.insert(out.made.end(), {files.cert.filename().string(), files.key.filename().string()});
  }
  return out;
}

}  // namespace teamtree::net
