// Authenticated teams (docs/semantics.md §8 "Strangers", README "Authenticated teams"): the processes of a
// team speak TLS with certificates of the team's own CA, made by `teamtree certs` (or by `launch`); a process
// without one cannot deliver a message; hostile connections to the world's or a robot's port (garbage, a BASP
// header announcing 2 GB, half a TLS handshake that stalls, 200 idle connections) are dropped, logged once,
// and change nothing; without certificates and without --insecure the processes refuse to start.

#include <openssl/pem.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>

#include <catch2/catch.hpp>

#include "hostile_peer.hpp"
#include "net_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

// What the attacks may add to the victim's peak memory: 16 MiB, and under AddressSanitizer
// (whose quarantine keeps freed memory from reuse) 512 MiB — still a quarter of the 2 GB a
// BASP header announces, which is what the bound is about.
#if defined(__SANITIZE_ADDRESS__)
constexpr long peak_growth_limit_kib = 512 * 1024;
#else
constexpr long peak_growth_limit_kib = 16 * 1024;
#endif

const std::vector<std::string> trio{"r1", "r2", "r3"};

struct trio_procs {
  process* world = nullptr;
  std::vector<process*> robots;
};

trio_procs start_trio(net_team& t, const std::string& team) {
  trio_procs p;
  p.world = &t.world(team);
  for (const auto& id : trio) p.robots.push_back(&t.robot(team, id));
  return p;
}

bool all_joined(const net_team& t, seconds_d timeout) {
  return wait_until(
      [&] {
        for (const auto& me : trio)
          for (const auto& other : trio)
            if (me != other && events_of(t.events({me}), "joined", other).empty()) return false;
        return true;
      },
      timeout);
}

// Every robot exits 0 with a report: done, no duplicate, nobody lost; every behavior once.
void expect_team_done(net_team& t, const std::vector<process*>& rs) {
  std::vector<std::vector<std::string>> nodes;
  for (size_t i = 0; i < rs.size(); ++i) {
    auto code = rs[i]->wait(40s);
    INFO(t.outputs(trio));
    REQUIRE(code.has_value());
    CHECK(*code == 0);
    auto r = t.report(trio[i]);
    REQUIRE(r.is_object());
    CHECK(r.value("outcome", "") == "done");
    CHECK(r.value("duplicates", -1) == 0);
    CHECK(lost_in(r).empty());
    nodes.push_back(own_nodes(r));
  }
  INFO(t.outputs(trio));
  CHECK(events_of(t.events(trio), "lost").empty());
  check_tea_once(count_nodes(nodes));
}

size_t count_lines(const std::string& text, const std::string& needle) {
  size_t n = 0;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) n += l.find(needle) != std::string::npos;
  return n;
}

// A team file in its own directory with the same team name and ports and a fourth robot r4,
// with certificates of its own CA (another team's, as far as TLS can tell).
std::string write_rogue_team(net_team& t, const std::string& team_name) {
  auto rogue = t.write_tea_team("rogue/team.yaml", team_name, 2, 4);
  t.certs(rogue);
  return rogue;
}

X509* read_cert(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return nullptr;
  X509* x = PEM_read_X509(f, nullptr, nullptr, nullptr);
  std::fclose(f);
  return x;
}

std::string name_field(X509* x, int nid) {
  char buf[256] = {0};
  X509_NAME_get_text_by_NID(X509_get_subject_name(x), nid, buf, sizeof buf);
  return buf;
}

std::vector<std::string> san_uris(X509* x) {
  std::vector<std::string> out;
  auto* names = static_cast<GENERAL_NAMES*>(X509_get_ext_d2i(x, NID_subject_alt_name, nullptr, nullptr));
  for (int i = 0; names && i < sk_GENERAL_NAME_num(names); ++i) {
    const GENERAL_NAME* g = sk_GENERAL_NAME_value(names, i);
    if (g->type == GEN_URI)
      out.emplace_back(reinterpret_cast<const char*>(ASN1_STRING_get0_data(g->d.uniformResourceIdentifier)),
                       static_cast<size_t>(ASN1_STRING_length(g->d.uniformResourceIdentifier)));
  }
  GENERAL_NAMES_free(names);
  return out;
}

// The X509 verification of `cert` against the CA certificate `ca` alone.
std::string verify(const std::string& ca, const std::string& cert) {
  X509* c = read_cert(cert);
  X509* a = read_cert(ca);
  if (!c || !a) return "unreadable";
  X509_STORE* store = X509_STORE_new();
  X509_STORE_add_cert(store, a);
  X509_STORE_CTX* ctx = X509_STORE_CTX_new();
  X509_STORE_CTX_init(ctx, store, c, nullptr);
  std::string out =
      X509_verify_cert(ctx) == 1 ? "" : X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx));
  X509_STORE_CTX_free(ctx);
  X509_STORE_free(store);
  X509_free(a);
  X509_free(c);
  return out;
}

int mode_of(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return -1;
  return static_cast<int>(st.st_mode & 0777);
}

// Hostile connections to `port` of the process `victim` while the team runs; what the test
// saw of each (the server closing them) and the victim's memory.
struct siege_result {
  bool garbage_closed = false, basp_closed = false, hello_closed = false;
  double hello_closed_after = 0;
  int idle_closed = 0;
  long hwm_before = 0, hwm_after = 0;
};

siege_result siege(process& victim, int port) {
  siege_result r;
  r.hwm_before = proc_status_kib(victim.pid(), "VmHWM");
  {
    raw_conn c(port);
    c.send(random_bytes(4096, 42));
    r.garbage_closed = c.closed_within(3s);
  }
  {
    raw_conn c(port);
    c.send(basp_header_2gb());
    r.basp_closed = c.closed_within(3s);
  }
  {
    raw_conn c(port);
    c.send(partial_client_hello());
    auto sent = clock_type::now();
    r.hello_closed = c.closed_within(5s);  // the loss timeout is 1 s: the stall outlasts it
    r.hello_closed_after = seconds_d(clock_type::now() - sent).count();
  }
  {
    std::vector<std::unique_ptr<raw_conn>> idle;
    for (int i = 0; i < 200; ++i) idle.push_back(std::make_unique<raw_conn>(port));
    for (auto& c : idle) r.idle_closed += c->closed_within(5s);
  }
  r.hwm_after = proc_status_kib(victim.pid(), "VmHWM");
  return r;
}

void check_siege(net_team& t, const std::vector<process*>& rs, process& victim, const std::string& victim_tag,
                 int port) {
  REQUIRE(all_joined(t, 10s));
  auto r = siege(victim, port);
  INFO("victim " << victim_tag << "\n" << t.output(victim_tag));
  THEN("each hostile connection is closed: at once, or once the handshake is late (1 s)") {
    CHECK(r.garbage_closed);
    CHECK(r.basp_closed);
    CHECK(r.hello_closed);
    CHECK(r.hello_closed_after > 0.5);
    CHECK(r.hello_closed_after < 3.0);
    CHECK(r.idle_closed == 200);
    AND_THEN("the victim's peak memory grew by less than 16 MiB (a 2 GB payload was never allocated)") {
      INFO("VmHWM before " << r.hwm_before << " KiB, after " << r.hwm_after << " KiB");
      CHECK(r.hwm_before > 0);
      CHECK(r.hwm_after - r.hwm_before < peak_growth_limit_kib);
      AND_THEN("the victim logged the drops, a line for each kind, not one for each connection") {
        bool logged = wait_until(
            [&] { return count_lines(t.output(victim_tag), "tls: dropped a connection") >= 3; }, 5s);
        const std::string out = t.output(victim_tag);
        CHECK(logged);
        CHECK(out.find("not a TLS peer of this team") != std::string::npos);
        CHECK(out.find("no complete TLS handshake within") != std::string::npos);
        CHECK(out.find("TLS handshakes at once") != std::string::npos);
        CHECK(count_lines(out, "tls: dropped") <= 8);
        AND_THEN("the team completes the task once, nobody lost") {
          expect_team_done(t, rs);
        }
      }
    }
  }
}

}  // namespace

SCENARIO("a team launched without certificates gets its own CA and completes over TLS",
         "[net][tls][launch]") {
  GIVEN("the tea team file at speed 4 and no certificates beside it") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_tls_launch", 4);
    auto json = (t.dir() / "report.json").string();
    REQUIRE_FALSE(fs::exists(net_team::certs_dir(team)));
    WHEN("it is launched") {
      auto& l = t.start("launch", {"launch", team, "--json", json});
      auto code = l.wait(60s);
      INFO(t.output("launch"));
      REQUIRE(code.has_value());
      THEN("it made the certificates beside the team file, and the team is done once, with TLS") {
        CHECK(*code == 0);
        for (const char* f :
             {"ca.crt", "ca.key", "world.crt", "robot-r1.crt", "robot-r2.key", "robot-r3.crt"})
          CHECK(fs::exists(fs::path(net_team::certs_dir(team)) / f));
        CHECK(l.out().find("--insecure") == std::string::npos);
        auto r = read_json(json);
        REQUIRE(r.is_object());
        CHECK(r.value("outcome", "") == "done");
        CHECK(r.value("duplicates", -1) == 0);
        CHECK(r["lost"].empty());
      }
      t.check_clean();
    }
  }
}

SCENARIO("a process without a certificate of the team's CA cannot join or deliver a message",
         "[net][tls][refused]") {
  GIVEN("three robots working over TLS, and a fourth robot r4 with certificates of another CA") {
    net_team t(6);
    auto team = t.write_tea_team("team.yaml", "tea_tls", 2);
    auto rogue = write_rogue_team(t, "tea_tls");
    auto rs = start_trio(t, team).robots;
    REQUIRE(all_joined(t, 10s));

    WHEN(
        "r4 starts with its certificates, then on plain TCP (--insecure), and a TLS client knocks on r1's "
        "port with another CA's certificate, with none, and with a teammate's") {
      auto& r4 = t.robot(rogue, "r4", {}, "r4");
      auto c4 = r4.wait(20s);
      auto& r4i = t.robot(rogue, "r4", {"--insecure"}, "r4-insecure");
      auto c4i = r4i.wait(20s);
      auto dir = net_team::certs_dir(rogue);
      auto other_ca = probe_tls(t.port(0), dir + "/robot-r4.crt", dir + "/robot-r4.key", 3s);
      auto none = probe_tls(t.port(0), "", "", 3s);
      auto own = net_team::certs_dir(team);
      auto teammate = probe_tls(t.port(0), own + "/robot-r2.crt", own + "/robot-r2.key", 3s);
      INFO(t.outputs({"r4", "r4-insecure"}));
      REQUIRE(c4.has_value());
      REQUIRE(c4i.has_value());
      THEN("both r4 exit 2 without starting anything, saying why") {
        CHECK(*c4 == 2);
        CHECK(r4.err().find("not of this team's CA") != std::string::npos);
        CHECK(*c4i == 2);
        CHECK(r4i.err().find("TLS") != std::string::npos);
        CHECK(events_of(t.events({"r4", "r4-insecure"}), "start").empty());
        AND_THEN("only the teammate's certificate gets through to CAF on r1's port (its BASP handshake)") {
          INFO("other CA: " << other_ca.error << "; none: " << none.error
                            << "; teammate: " << teammate.error);
          CHECK(other_ca.app_bytes == 0);
          CHECK(none.app_bytes == 0);
          CHECK(teammate.handshake);
          CHECK(teammate.app_bytes >= 32);
          AND_THEN("the world and r1 logged the refusals") {
            auto dropped = [&](const std::string& tag) {
              return t.output(tag).find("tls: dropped a connection") != std::string::npos;
            };
            CHECK(wait_until([&] { return dropped("world") && dropped("r1"); }, 5s));
            AND_THEN("the team completes the task once, nobody lost, r4 in no report") {
              expect_team_done(t, rs);
              for (const auto& id : trio) CHECK_FALSE(t.report(id)["robots"].contains("r4"));
            }
          }
        }
      }
    }
    t.finish();
  }
}

SCENARIO("hostile connections to the world's port during a run change nothing", "[net][tls][hostile]") {
  GIVEN("three robots working over TLS at speed 2 (loss timeout 1 s)") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_siege_world", 2);
    auto p = start_trio(t, team);
    WHEN("the world's port gets garbage, a 2 GB BASP header, half a ClientHello, 200 idle connections") {
      check_siege(t, p.robots, *p.world, "world", t.world_port());
    }
    t.finish();
  }
}

SCENARIO("hostile connections to a robot's port during a run change nothing", "[net][tls][hostile]") {
  GIVEN("three robots working over TLS at speed 2 (loss timeout 1 s)") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_siege_robot", 2);
    auto rs = start_trio(t, team).robots;
    WHEN("r1's port gets garbage, a 2 GB BASP header, half a ClientHello, 200 idle connections") {
      check_siege(t, rs, *rs[0], "r1", t.port(0));
    }
    t.finish();
  }
}

TEST_CASE("teamtree certs makes a CA and a key and certificate per robot and for the world",
          "[net][tls][certs]") {
  net_team t;
  auto team = t.write_tea_team("team.yaml", "tea certs/team", 4);  // a name with a space and a slash
  t.certs(team);
  const auto dir = net_team::certs_dir(team);
  CHECK(mode_of(dir) == 0700);
  const std::string ca = dir + "/ca.crt";
  struct who {
    std::string file, unit, cn, uri;
  };
  std::vector<who> all{{"world", "world", "world", "teamtree:tea%20certs%2Fteam/world"}};
  for (const auto& id : trio)
    all.push_back({"robot-" + id, "robot", id, "teamtree:tea%20certs%2Fteam/robot/" + id});
  for (const auto& w : all) {
    INFO(w.file);
    const std::string crt = dir + "/" + w.file + ".crt", key = dir + "/" + w.file + ".key";
    CHECK(mode_of(key) == 0600);
    CHECK(mode_of(crt) == 0644);
    CHECK(verify(ca, crt).empty());
    X509* x = read_cert(crt);
    REQUIRE(x);
    CHECK(name_field(x, NID_commonName) == w.cn);
    CHECK(name_field(x, NID_organizationName) == "tea certs/team");
    CHECK(name_field(x, NID_organizationalUnitName) == w.unit);
    CHECK(san_uris(x) == std::vector<std::string>{w.uri});
    CHECK(X509_check_purpose(x, X509_PURPOSE_SSL_SERVER, 0) == 1);
    CHECK(X509_check_purpose(x, X509_PURPOSE_SSL_CLIENT, 0) == 1);
    X509_free(x);
  }
  CHECK(mode_of(dir + "/ca.key") == 0600);
  X509* cax = read_cert(ca);
  REQUIRE(cax);
  CHECK(X509_check_ca(cax) >= 1);
  X509_free(cax);

  SECTION("made again, it keeps them; --force makes a new CA the old certificates fail against") {
    const std::string before = read_text(ca);
    t.certs(team);
    CHECK(read_text(ca) == before);
    auto old_cert = t.write("old-r1.crt", read_text(dir + "/robot-r1.crt"));
    t.certs(team, {"--force"});
    CHECK(read_text(ca) != before);
    CHECK(verify(ca, dir + "/robot-r1.crt").empty());
    CHECK_FALSE(verify(ca, old_cert).empty());
  }
  SECTION("another team's certificates are not made into this directory") {
    auto other = t.write_tea_team("other.yaml", "another_team", 4);
    auto& p = t.start("certs-other", {"certs", other, "-o", dir});
    auto code = p.wait(30s);
    REQUIRE(code.has_value());
    CHECK(*code == 2);
    CHECK(p.err().find("holds the CA of team 'tea certs/team'") != std::string::npos);
  }
}

TEST_CASE("without certificates and without --insecure, robot, world and launch refuse to start",
          "[net][tls][refused]") {
  net_team t;
  auto team = t.write_tea_team("team.yaml", "tea_nocerts", 4);
  auto expect_refusal = [&](const std::string& tag, const std::vector<std::string>& args) {
    auto& p = t.start(tag, args);
    auto code = p.wait(15s);
    INFO(t.output(tag));
    REQUIRE(code.has_value());
    CHECK(*code == 2);
    CHECK(p.err().find("teamtree certs " + team) != std::string::npos);
    CHECK(p.err().find("--insecure") != std::string::npos);
    CHECK(p.out().find("listening") == std::string::npos);
  };
  expect_refusal("world", {"world", "--team", team});
  expect_refusal("robot", {"robot", "--team", team, "--id", "r1"});
  expect_refusal("launch", {"launch", team, "--certs", (t.dir() / "nowhere").string()});
  CHECK(processes_mentioning(t.dir().string()).empty());

  SECTION("a missing or broken key is named, and the process exits 2 (CAF would abort)") {
    t.certs(team);
    auto key = net_team::certs_dir(team) + "/robot-r1.key";
    fs::remove(key);
    auto& p = t.start("robot-nokey", {"robot", "--team", team, "--id", "r1"});
    auto code = p.wait(15s);
    REQUIRE(code.has_value());
    CHECK(*code == 2);
    CHECK(p.err().find("robot-r1.key: no such file") != std::string::npos);
    write_text(key, "not a key\n");
    auto& q = t.start("robot-badkey", {"robot", "--team", team, "--id", "r1"});
    code = q.wait(15s);
    REQUIRE(code.has_value());
    CHECK(*code == 2);
    CHECK(q.err().find("robot-r1.key: not a PEM private key") != std::string::npos);
    fs::copy_file(net_team::certs_dir(team) + "/robot-r2.key", key, fs::copy_options::overwrite_existing);
    auto& w = t.start("robot-wrongkey", {"robot", "--team", team, "--id", "r1"});
    code = w.wait(15s);
    REQUIRE(code.has_value());
    CHECK(*code == 2);
    CHECK(w.err().find("robot-r1.key: not the key of") != std::string::npos);
  }
}

SCENARIO("an --insecure world stuck allocating a 2 GB BASP payload still ends within 2 s of SIGTERM",
         "[net][tls][insecure][signal]") {
  // README "Authenticated teams": on plain TCP one 32-byte header makes CAF allocate what it
  // announces; that is why TLS is the default. The world must still answer SIGTERM.
  GIVEN("a world on plain TCP that got a BASP header announcing 2 GB") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_insecure", 4);
    process& w = t.world(team, {"--insecure"});
    raw_conn c(t.world_port());
    c.send(basp_header_2gb());
    bool allocating = wait_until([&] { return proc_status_kib(w.pid(), "VmRSS") > 100 * 1024; }, 10s);
    REQUIRE(allocating);
    WHEN("it gets SIGTERM") {
      auto sent = clock_type::now();
      w.signal(SIGTERM);
      auto code = w.wait(5s);
      double took = seconds_d(clock_type::now() - sent).count();
      THEN("it exits within 2 s") {
        INFO(t.output("world"));
        REQUIRE(code.has_value());
        CHECK(took < 2.0);
      }
    }
    t.finish();
  }
}
