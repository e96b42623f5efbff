#include "sacnav/experiment/claim.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav {

namespace {

std::string host_name() {
  char buffer[256] = {0};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

std::string format_claim(const ClaimInfo& c) {
  char line[512];
  std::snprintf(line, sizeof line, "host %s\npid %lld\nstart_time %.3f\nheartbeat %.3f\ntoken %s\n",
                c.host.c_str(), static_cast<long long>(c.pid), c.start_time, c.heartbeat,
                c.token.c_str());
  return line;
}

/// A name beside `path` that no other process uses.
std::string unique_beside(const std::string& path, const char* what) {
  static unsigned counter = 0;
  char suffix[160];
  std::snprintf(
      suffix, sizeof suffix, ".%s.%s.%lld.%u.%lld", what, host_name().c_str(),
      static_cast<long long>(::getpid()), counter++,
      static_cast<long long>(std::chrono::steady_clock::now().time_since_epoch().count()));
  return path + suffix;
}

/// Writes `text` to a new file at `path` and syncs it; false on any error.
bool write_new_file(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) &&
                  ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) ::unlink(path.c_str());
  return ok;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  if (!in) return "";
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::optional<ClaimInfo> parse_claim(const std::string& text) {
  if (text.empty()) return std::nullopt;
  ClaimInfo c;
  std::istringstream in(text);
  std::string key;
  int fields = 0;
  while (in >> key) {
    if (key == "host") {
      in >> c.host;
    } else if (key == "pid") {
      in >> c.pid;
    } else if (key == "start_time") {
      in >> c.start_time;
    } else if (key == "heartbeat") {
      in >> c.heartbeat;
    } else if (key == "token") {
      in >> c.token;
    } else {
      return std::nullopt;
    }
    if (!in) return std::nullopt;
    ++fields;
  }
  if (fields != 5) return std::nullopt;
  return c;
}

/// Creates the claim file `path` holding `text` atomically: complete or absent, never partial.
/// False if it exists already.
bool create_claim_file(const std::string& path, const std::string& text) {
  const std::string temporary = unique_beside(path, "new");
  if (!write_new_file(temporary, text)) {
    throw InputError(path + ": cannot write a claim file beside it: " + std::strerror(errno));
  }
  const bool created = ::link(temporary.c_str(), path.c_str()) == 0;
  const int error = errno;
  ::unlink(temporary.c_str());
  if (!created && error != EEXIST) {
    throw InputError(path + ": cannot create the claim file: " + std::strerror(error));
  }
  return created;
}

/// Takeover tickets per stale claim: one for each taker that died while holding the one before.
constexpr int kMaxTakeoverLevels = 8;

/// The takeover ticket of level `level` for the claim `path` holding `token`.
std::string takeover_ticket(const std::string& path, const std::string& token, int level) {
  std::string safe = token;  // a foreign claim file's token may hold any non-space byte
  for (char& c : safe) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  }
  return path + ".takeover." + safe + "." + std::to_string(level);
}

}  // namespace

double unix_time_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::optional<ClaimInfo> read_claim(const std::string& path) {
  return parse_claim(read_all(path));
}

std::optional<Claim> Claim::try_acquire(const std::string& path, double stale_after) {
  ClaimInfo mine;
  mine.host = host_name();
  mine.pid = ::getpid();
  mine.start_time = unix_time_now();
  mine.heartbeat = mine.start_time;
  {
    char token[128];
    std::snprintf(
        token, sizeof token, "%s-%lld-%lld", mine.host.c_str(), static_cast<long long>(mine.pid),
        static_cast<long long>(std::chrono::system_clock::now().time_since_epoch().count()));
    mine.token = token;
  }
  const std::string text = format_claim(mine);
  if (create_claim_file(path, text)) return Claim(path, mine);

  // Held: take it over only if its heartbeat is stale. Of several processes that judge the same
  // claim stale, one may replace it: the one that creates its takeover ticket (link(), exclusive
  // like the claim itself). The winner checks that the claim is still the one it judged stale,
  // replaces it with a rename (never leaving the path absent, so no third process can create a
  // claim in between) and removes its ticket. A ticket left by a taker that died between those
  // two steps goes stale like a claim, and the next level's ticket is used instead.
  const std::string seen = read_all(path);
  const std::optional<ClaimInfo> held = parse_claim(seen);
  if (!held) return std::nullopt;  // being replaced right now: try again later
  if (unix_time_now() - held->heartbeat <= stale_after) return std::nullopt;
  std::vector<std::string> tickets;
  const auto drop_tickets = [&tickets] {
    for (const std::string& t : tickets) ::unlink(t.c_str());
  };
  for (int level = 0;; ++level) {
    if (level == kMaxTakeoverLevels) return std::nullopt;
    const std::string ticket = takeover_ticket(path, held->token, level);
    if (create_claim_file(ticket, text)) {
      tickets.push_back(ticket);
      break;
    }
    const std::optional<ClaimInfo> taker = read_claim(ticket);
    if (!taker || unix_time_now() - taker->heartbeat <= stale_after) {
      return std::nullopt;  // another process is taking it over
    }
    tickets.push_back(ticket);  // its taker died: removed with ours
  }
  if (read_all(path) != seen) {  // refreshed by its holder, or already taken over
    drop_tickets();
    return std::nullopt;
  }
  write_file_atomic(path, text);
  drop_tickets();
  return Claim(path, mine);
}

bool Claim::refresh() {
  const std::optional<ClaimInfo> current = read_claim(path_);
  if (!current || current->token != info_.token) return false;
  info_.heartbeat = unix_time_now();
  write_file_atomic(path_, format_claim(info_));
  return true;
}

void Claim::release() {
  const std::optional<ClaimInfo> current = read_claim(path_);
  if (current && current->token == info_.token) ::unlink(path_.c_str());
}

}  // namespace sacnav
