#pragma once
// A team's own certificates: one CA a team, a key and a certificate signed by it for the world
// and for each robot, made with the OpenSSL library (no openssl CLI, no external CA). Each
// certificate names its team and whom it stands for (subject O = team, OU = role, CN = id; SAN
// URI teamtree:<team>/robot/<id> or teamtree:<team>/world), so a process can tell which
// teammate a peer's certificate is for. No CAF here.
//
// A directory holds: ca.crt, ca.key (only needed to make more certificates), world.crt,
// world.key, robot-<id>.crt, robot-<id>.key. Keys are written 0600, the directory 0700.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace teamtree::net {

/// Whom a certificate of a team's CA stands for.
struct cert_identity {
  std::string team;
  std::string role;  // "robot", "world" or "ca"
  std::string id;    // the robot's id; "world" for the world

  static cert_identity robot(std::string team, std::string id) {
    return {std::move(team), "robot", std::move(id)};
  }
  static cert_identity world(std::string team) { return {std::move(team), "world", "world"}; }
  /// "robot 'r1' of team 'tea'", "the world of team 'tea'".
  std::string describe() const;
  bool operator==(const cert_identity& o) const { return team == o.team && role == o.role && id == o.id; }
  bool operator!=(const cert_identity& o) const { return !(*this == o); }
};

/// A failure making or reading certificates; the message names the file.
struct certs_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The certificate and key of one process.
struct cert_files {
  std::filesystem::path cert, key;
};

std::filesystem::path ca_cert_path(const std::filesystem::path& dir);
std::filesystem::path ca_key_path(const std::filesystem::path& dir);
/// robot-<id>.crt/.key or world.crt/.key in `dir`.
cert_files files_for(const std::filesystem::path& dir, const cert_identity& who);

/// Where the certificates of a team file live unless told otherwise: beside it, named after it
/// (configs/team_tea.yaml → configs/team_tea.certs).
std::filesystem::path default_certs_dir(const std::string& team_file);

/// Validity of the certificates made, in days.
inline constexpr int cert_validity_days = 3650;

struct certs_made {
  std::vector<std::string> made;  // file names written
  std::vector<std::string> kept;  // file names that were there already and are still good
};

/// Makes in `dir` what is missing for `team`: the CA unless `dir` holds this team's, then a key
/// and a certificate for the world and for each robot id that has none (a certificate of
/// another CA or for someone else is made again). `force`: a new CA and everything new. Safe
/// against a concurrent call on the same directory (a lock). Throws certs_error.
certs_made make_team_certs(const std::filesystem::path& dir, const std::string& team,
                           const std::vector<std::string>& robot_ids, bool force = false);

/// What is wrong with the files a process would hand to TLS, naming the file, or "" when they
/// are fine: each exists and is readable PEM; the certificate is signed by the CA, valid now,
/// for `who`; the key is the certificate's.
std::string check_cert_files(const std::filesystem::path& ca, const cert_files& files,
                             const cert_identity& who);

/// The identity a PEM certificate carries (subject and SAN agreeing), if it is one of ours.
std::optional<cert_identity> read_identity(const std::string& pem);

}  // namespace teamtree::net
