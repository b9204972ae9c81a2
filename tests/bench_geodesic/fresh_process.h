// One exact-geodesic run in a fresh process, for the side-by-side benchmark against the peers of
// ../shared/peers (VTP, Kirsanov's MMP): `PEER MESH.off SOURCE OUT.txt` prints time_s=... (the
// propagation alone) and writes one distance per vertex; hcut's own run is `hcut geodesic MESH
// --source V --out OUT.txt --json` (its "time_s"). The peak RSS is the child's, from wait4.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace hcut::bench {

struct FreshRun {
  bool ok = false;
  double seconds = 0;  // the propagation's own time, as the program reports it
  long rss_kb = 0;     // the child's peak resident set
  std::vector<double> distance;
};

// Starts the children. A child's peak RSS (wait4's ru_maxrss) starts at its parent's RSS when it
// was forked, so the children are started by a small launcher process forked before the benchmark
// loads any mesh: start_launcher() must be called first, while this process is still small.
class Launcher {
 public:
  static Launcher& get() {
    static Launcher l;
    return l;
  }
  // Runs argv (argv[0] a path) with stdout to `out_path`; returns its exit status (-1: could not
  // run it), *rss_kb its peak RSS.
  int run(const std::vector<std::string>& argv, const std::string& out_path, long* rss_kb) {
    std::string req = out_path;
    for (const std::string& a : argv) req += '\t' + a;
    req += '\n';
    if (write(to_, req.data(), req.size()) != ssize_t(req.size())) return -1;
    long reply[2] = {-1, 0};
    if (read(from_, reply, sizeof reply) != ssize_t(sizeof reply)) return -1;
    *rss_kb = reply[1];
    return int(reply[0]);
  }

 private:
  Launcher() {
    int down[2], up[2];
    if (pipe(down) != 0 || pipe(up) != 0) std::abort();
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid < 0) std::abort();
    if (pid == 0) {
      close(down[1]);
      close(up[0]);
      serve(down[0], up[1]);
      _exit(0);
    }
    close(down[0]);
    close(up[1]);
    to_ = down[1];
    from_ = up[0];
  }
  [[noreturn]] static void serve(int in, int out) {
    std::string buf;
    char c;
    while (read(in, &c, 1) == 1) {
      if (c != '\n') {
        buf += c;
        continue;
      }
      std::vector<std::string> parts;
      std::size_t at = 0;
      for (std::size_t tab; (tab = buf.find('\t', at)) != std::string::npos; at = tab + 1)
        parts.push_back(buf.substr(at, tab - at));
      parts.push_back(buf.substr(at));
      buf.clear();
      long reply[2] = {-1, 0};
      const pid_t pid = fork();
      if (pid == 0) {
        if (!std::freopen(parts[0].c_str(), "w", stdout) || !std::freopen("/dev/null", "w", stderr)) _exit(127);
        std::vector<char*> args;
        for (std::size_t i = 1; i < parts.size(); ++i) args.push_back(const_cast<char*>(parts[i].c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        _exit(127);
      }
      int status = 0;
      rusage ru{};
      if (pid > 0 && wait4(pid, &status, 0, &ru) == pid) {
        reply[0] = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        reply[1] = ru.ru_maxrss;
      }
      if (write(out, reply, sizeof reply) != ssize_t(sizeof reply)) break;
    }
    _exit(0);
  }
  int to_ = -1, from_ = -1;
};

inline void start_launcher() { (void)Launcher::get(); }

inline int run_child(const std::vector<std::string>& argv, const std::string& out_path, long* rss_kb) {
  return Launcher::get().run(argv, out_path, rss_kb);
}

inline std::vector<double> read_distances(const std::string& path) {
  std::vector<double> d;
  std::ifstream in(path);
  std::string tok;
  while (in >> tok) d.push_back(tok == "inf" ? INFINITY : std::strtod(tok.c_str(), nullptr));
  return d;
}

// A peer of ../shared/peers on an OFF file.
inline FreshRun run_peer(const std::string& exe, const std::string& off, int source, const std::string& tmp) {
  FreshRun r;
  long rss = 0;
  if (run_child({exe, off, std::to_string(source), tmp + ".dist"}, tmp + ".out", &rss) != 0) return r;
  std::ifstream in(tmp + ".out");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("time_s=", 0) == 0) r.seconds = std::strtod(line.c_str() + 7, nullptr), r.ok = true;
  r.rss_kb = rss;
  r.distance = read_distances(tmp + ".dist");
  return r;
}

// hcut's CLI on a mesh file.
inline FreshRun run_hcut(const std::string& hcut, const std::string& mesh, int source, const std::string& tmp) {
  FreshRun r;
  long rss = 0;
  if (run_child({hcut, "geodesic", mesh, "--source", std::to_string(source), "--out", tmp + ".dist", "--json"},
                tmp + ".out", &rss) != 0)
    return r;
  std::ifstream in(tmp + ".out");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string json = ss.str();
  const std::size_t at = json.find("\"time_s\":");
  if (at == std::string::npos) return r;
  r.seconds = std::strtod(json.c_str() + at + 9, nullptr);
  r.ok = true;
  r.rss_kb = rss;
  r.distance = read_distances(tmp + ".dist");
  return r;
}

// Largest |a - b| over the vertices finite in both, relative to b's largest finite distance.
inline double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return INFINITY;
  double err = 0, mx = 0;
  for (std::size_t v = 0; v < a.size(); ++v)
    if (std::isfinite(a[v]) && std::isfinite(b[v])) {
      err = std::max(err, std::fabs(a[v] - b[v]));
      mx = std::max(mx, b[v]);
    }
  return err / std::max(mx, 1e-300);
}

// Writes a triangle mesh as a plain OFF file (the peers read only OFF).
inline void write_off(const Mesh& m, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << m.n_vertices() << ' ' << m.n_faces() << " 0\n";
  for (const auto v : m.vertices()) {
    const auto p = m.point(v);
    out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  for (const auto f : m.faces()) {
    out << 3;
    for (const auto v : m.fv_range(f)) out << ' ' << v.idx();
    out << '\n';
  }
}

}  // namespace hcut::bench
