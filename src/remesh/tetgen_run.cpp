// Runs TetGen's library (tetgenio / tetrahedralize) on a PLC in a forked child process: TetGen's
// thrown ints become TetgenError with its reason, and its exit/abort/crash never kills the caller.
// The result comes back through an unlinked temporary file (else a memfd, else the pipe) after a
// header on a pipe, read straight into the caller's tables; TetGen's printing goes to a temporary
// file. O(output).
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <tetgen.h>

#include <cerrno>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>
#include <string>
#include <vector>

#include "util/stopwatch.hpp"
#include "remesh/tetgen_run.hpp"
#include "util/huge_pages.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/remesh.hpp"

namespace meshbrep {
namespace {

struct Header {
    // 0 ok, 1 TetGen threw an int, 2 other exception, 3 out of the memory the child was given
    std::int32_t status = 0;
    std::int32_t code = 0;
    std::int32_t on_pipe = 0;  // 1: the arrays follow the header on the pipe (no data file, or it failed)
    std::uint64_t points = 0, tets = 0, attributes = 0, triangles = 0;
    double seconds = 0;
    double cpu_seconds = 0;
    std::uint64_t peak_resident = 0;  // the child's growth in resident memory, bytes (VmHWM)
};

bool write_all(int fd, const void* data, std::size_t n) {
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        const ssize_t k = ::write(fd, p, n);
        if (k < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        p += k;
        n -= std::size_t(k);
    }
    return true;
}

std::string tetgen_reason(int code) {
    switch (code) {
        case 1: return "out of memory";
        case 2: return "internal error";
        case 3: return "a self-intersection was detected in the input facets";
        case 4: return "a very small input feature size was detected (facets nearly touch)";
        case 5: return "two very close input facets were detected";
        case 10: return "invalid input (an input error was detected)";
        default: return "error code " + std::to_string(code);
    }
}

// The last few non-empty lines TetGen printed.
std::string last_words(const std::string& log, int lines = 3) {
    std::vector<std::string> all;
    std::size_t i = 0;
    while (i < log.size()) {
        std::size_t j = log.find('\n', i);
        if (j == std::string::npos) j = log.size();
        std::string line = log.substr(i, j - i);
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
        if (!line.empty()) all.push_back(line);
        i = j + 1;
    }
    std::string out;
    for (std::size_t k = all.size() > std::size_t(lines) ? all.size() - lines : 0; k < all.size(); ++k)
        out += (out.empty() ? "" : " / ") + all[k];
    return out;
}

// A "Name:   123 kB" field of /proc/self/status in bytes (0 when unreadable). Async-signal-safe
// (open, read, close, no allocation), for the child's crash handler.
std::uint64_t proc_status_bytes(const char* name) {
    char buf[4096];
    const int fd = ::open("/proc/self/status", O_RDONLY | O_CLOEXEC);
    if (fd < 0) return 0;
    std::size_t n = 0;
    for (ssize_t k; n < sizeof buf - 1 && (k = ::read(fd, buf + n, sizeof buf - 1 - n)) != 0;) {
        if (k < 0) {
            if (errno == EINTR) continue;
            break;
        }
        n += std::size_t(k);
    }
    ::close(fd);
    buf[n] = '\0';
    const std::size_t len = std::strlen(name);
    for (const char* line = buf; *line;) {
        if (std::strncmp(line, name, len) == 0 && line[len] == ':') {
            std::uint64_t kb = 0;
            for (const char* c = line + len + 1; *c && *c != '\n'; ++c)
                if (*c >= '0' && *c <= '9') kb = 10 * kb + std::uint64_t(*c - '0');
            return kb << 10;
        }
        const char* next = std::strchr(line, '\n');
        if (!next) break;
        line = next + 1;
    }
    return 0;
}

// The child's memory limit, set after the fork (RLIMIT_AS = its address space then + the budget),
// and what its crash handler needs: TetGen 1.5 often dies in its own cleanup after it throws
// "out of memory", so a crash after its resident memory grew by half the budget or more is
// reported as that. (The peaks VmPeak and VmHWM come from the parent with the fork; VmHWM is reset
// at the start, VmPeak cannot be.)
struct ChildMemory {
    std::uint64_t budget = 0;  // 0: no limit
    std::uint64_t resident_at_start = 0;
    int fd = -1;               // the header pipe
};
ChildMemory child_memory;

std::uint64_t resident_growth() {
    const std::uint64_t rss = proc_status_bytes("VmHWM");
    return rss > child_memory.resident_at_start ? rss - child_memory.resident_at_start : 0;
}

bool near_memory_limit() { return child_memory.budget > 0 && resident_growth() >= child_memory.budget / 2; }

void set_peaks(Header& h) { h.peak_resident = resident_growth(); }

extern "C" void child_crashed(int sig) {
    if (near_memory_limit()) {
        Header h;
        h.status = 3;
        set_peaks(h);
        write_all(child_memory.fd, &h, sizeof h);
        ::_exit(0);
    }
    std::signal(sig, SIG_DFL);
    ::raise(sig);
}

// In the child: the address-space limit, and the crash handler that recognises running into it.
void limit_child_memory(std::uint64_t budget, int header_fd) {
    ChildMemory& c = child_memory;
    c.fd = header_fd;
    // "5": the resident high-water mark starts again from the current size (the parent's is inherited).
    if (const int fd = ::open("/proc/self/clear_refs", O_WRONLY | O_CLOEXEC); fd >= 0) {
        (void)!::write(fd, "5", 1);
        ::close(fd);
    }
    c.resident_at_start = proc_status_bytes("VmRSS");
    if (budget == 0) return;
    struct rlimit lim;
    if (::getrlimit(RLIMIT_AS, &lim) != 0) return;
    const std::uint64_t want = proc_status_bytes("VmSize") + budget;
    if (lim.rlim_max != RLIM_INFINITY && want > lim.rlim_max) lim.rlim_cur = lim.rlim_max;
    else lim.rlim_cur = rlim_t(want);
    if (::setrlimit(RLIMIT_AS, &lim) != 0) return;
    c.budget = budget;
    struct sigaction sa {};
    sa.sa_handler = child_crashed;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    for (int sig : {SIGSEGV, SIGABRT, SIGBUS}) ::sigaction(sig, &sa, nullptr);
}

// Child side: fill tetgenio, run, stream the result. Never returns.
[[noreturn]] void child_run(const Plc& plc, const std::vector<MeshVertexId>& used,
                            const std::vector<std::uint32_t>& local, const std::string& switches, int fd, int data_fd) {
    Header h;
    try {
        tetgenio in, out;
        // The input tables on fresh (huge) pages: in this forked child, heap allocations land on
        // the parent's pages and copy each on its first write. One polygon per facet, all from
        // pooled arrays. tetgenio would delete[] them, so the guard below hides them from its
        // destructor (which runs only when TetGen throws).
        const std::size_t nf = plc.facets.size();
        io::MappedArray<REAL> points(used.size() * 3);
        io::MappedArray<tetgenio::facet> facets(nf);
        io::MappedArray<tetgenio::polygon> polygons(nf);
        io::MappedArray<int> corners(3 * nf), markers(nf);
        struct HideInput {
            tetgenio& io;
            ~HideInput() {
                io.numberoffacets = 0;
                io.pointlist = nullptr, io.facetlist = nullptr, io.facetmarkerlist = nullptr;
            }
        } hide{in};
        in.firstnumber = 0;
        in.numberofpoints = int(used.size());
        in.pointlist = points.data();
        for (std::size_t i = 0; i < used.size(); ++i)
            for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = plc.points[used[i]][k];
        in.numberoffacets = int(nf);
        in.facetlist = facets.data();
        in.facetmarkerlist = markers.data();
        for (std::size_t f = 0; f < nf; ++f) {
            tetgenio::facet& fa = in.facetlist[f];
            tetgenio::init(&fa);
            fa.numberofpolygons = 1;
            fa.polygonlist = &polygons[f];
            tetgenio::init(fa.polygonlist);
            fa.polygonlist->numberofvertices = 3;
            fa.polygonlist->vertexlist = &corners[3 * f];
            for (int k = 0; k < 3; ++k) corners[3 * f + k] = int(local[plc.facets[f][k].value]);
            in.facetmarkerlist[f] = plc.facet_marker[f];
        }
        if (!plc.holes.empty()) {
            in.numberofholes = int(plc.holes.size());
            in.holelist = new REAL[plc.holes.size() * 3];
            for (std::size_t i = 0; i < plc.holes.size(); ++i)
                for (int k = 0; k < 3; ++k) in.holelist[3 * i + k] = plc.holes[i][k];
        }
        if (!plc.regions.empty()) {
            in.numberofregions = int(plc.regions.size());
            in.regionlist = new REAL[plc.regions.size() * 5];
            for (std::size_t i = 0; i < plc.regions.size(); ++i) {
                for (int k = 0; k < 3; ++k) in.regionlist[5 * i + k] = plc.regions[i].seed[k];
                in.regionlist[5 * i + 3] = plc.regions[i].attribute;
                in.regionlist[5 * i + 4] = plc.regions[i].max_volume > 0 ? plc.regions[i].max_volume : -1.0;
            }
        }
        // TetGen talks (without Q) into the log, unbuffered, so that its last words before a crash
        // survive: Debian's TetGen 1.5.0 dies in its own cleanup after every error it throws.
        std::setvbuf(stdout, nullptr, _IONBF, 0);
        std::string quiet_off;
        for (char c : switches)
            if (c != 'Q') quiet_off.push_back(c);
        std::vector<char> sw(quiet_off.begin(), quiet_off.end());
        sw.push_back('\0');
        const Stopwatch watch;
        const double c0 = cpu_now();
        // The background mesh of sizes (-m): tetgenio frees what it holds, so it gets its own arrays.
        tetgenio bg;
        if (plc.background) {
            const BackgroundSizes& g = *plc.background;
            bg.firstnumber = 0;
            bg.numberofpoints = int(g.points.size());
            bg.pointlist = new REAL[3 * g.points.size()];
            for (std::size_t i = 0; i < g.points.size(); ++i)
                for (int k = 0; k < 3; ++k) bg.pointlist[3 * i + k] = g.points[i][k];
            bg.numberofpointmtrs = 1;
            bg.pointmtrlist = new REAL[g.size.size()];
            std::copy(g.size.begin(), g.size.end(), bg.pointmtrlist);
            bg.numberofcorners = 4;
            bg.numberoftetrahedra = int(g.tets.size());
            bg.tetrahedronlist = new int[4 * g.tets.size()];
            for (std::size_t t = 0; t < g.tets.size(); ++t)
                for (int k = 0; k < 4; ++k) bg.tetrahedronlist[4 * t + k] = int(g.tets[t][k]);
        }
        tetrahedralize(sw.data(), &in, &out, nullptr, plc.background ? &bg : nullptr);
        h.cpu_seconds = cpu_now() - c0;
        h.seconds = watch.seconds();
        h.points = std::uint64_t(out.numberofpoints);
        h.tets = std::uint64_t(out.numberoftetrahedra);
        h.attributes = std::uint64_t(out.numberoftetrahedronattributes);
        h.triangles = std::uint64_t(out.numberoftrifaces);
        set_peaks(h);
        std::fflush(stdout);
        if (out.numberofcorners != 4) throw 2;
        // The arrays go to the data file when there is one (written at once, read by the caller
        // after the header: no ping-pong through the pipe), else (or when writing it fails, e.g.
        // a full disk) after the header on the pipe.
        auto arrays_to = [&](int afd) {
            return write_all(afd, out.pointlist, sizeof(REAL) * 3 * h.points) &&
                   write_all(afd, out.tetrahedronlist, sizeof(int) * 4 * h.tets) &&
                   (h.attributes == 0 ||
                    write_all(afd, out.tetrahedronattributelist, sizeof(REAL) * h.attributes * h.tets)) &&
                   write_all(afd, out.trifacelist, sizeof(int) * 3 * h.triangles) &&
                   (out.trifacemarkerlist != nullptr
                        ? write_all(afd, out.trifacemarkerlist, sizeof(int) * h.triangles)
                        : write_all(afd, std::vector<int>(h.triangles, 0).data(), sizeof(int) * h.triangles));
        };
        bool ok;
        if (data_fd >= 0 && arrays_to(data_fd)) ok = write_all(fd, &h, sizeof h);
        else h.on_pipe = 1, ok = write_all(fd, &h, sizeof h) && arrays_to(fd);
        std::fflush(stdout);
        ::_exit(ok ? 0 : 3);
    } catch (int code) {
        h = Header{};
        h.status = code == 1 && child_memory.budget > 0 ? 3 : 1;
        h.code = code;
    } catch (const std::bad_alloc&) {
        h = Header{};
        h.status = child_memory.budget > 0 ? 3 : 1;
        h.code = 1;
    } catch (...) {
        h = Header{};
        h.status = near_memory_limit() ? 3 : 2;
    }
    set_peaks(h);
    std::fflush(stdout);
    write_all(fd, &h, sizeof h);
    ::_exit(0);
}

// The PLC's points that its facets use, compacted in order of first use (TetGen would insert
// stray ones too): used[i] is the i-th point passed, local[v] the position of PLC point v.
struct UsedPoints {
    std::vector<MeshVertexId> used;
    std::vector<std::uint32_t> local;
};
UsedPoints used_points(const Plc& plc) {
    UsedPoints u;
    u.local.assign(plc.points.size(), UINT32_MAX);
    for (const auto& f : plc.facets)
        for (MeshVertexId v : f) {
            if (v.value >= plc.points.size()) throw TetgenError(10, "facet refers to a missing point");
            if (u.local[v.value] == UINT32_MAX) u.local[v.value] = std::uint32_t(u.used.size()), u.used.push_back(v);
        }
    return u;
}

// What connects this process with TetGen's child: a temporary file for its messages, a pipe for
// the header (and the arrays when there is no data file), and the data file for the arrays.
struct Channel {
    std::FILE* log_file = nullptr;
    int fds[2] = {-1, -1};
    int data_fd = -1;
    const char* transfer = "pipe";  // "file", "memfd" or "pipe"

    Channel() {
        log_file = std::tmpfile();
        if (!log_file) throw TetgenError(-1, "cannot create a temporary file for TetGen's messages");
        if (::pipe(fds) != 0) {
            std::fclose(log_file);
            throw TetgenError(-1, std::string("cannot create a pipe: ") + std::strerror(errno));
        }
        // The result's arrays come back through an unlinked file in TMPDIR (its page cache takes
        // big folios, far cheaper per byte than a memfd's), else a memfd (-1 if neither: the pipe).
        if (const char* e = std::getenv("MESHBREP_TETGEN_PIPE"); !e || !*e || std::string(e) == "0") {
            const char* dir = std::getenv("TMPDIR");
#ifdef O_TMPFILE
            data_fd = ::open(dir && *dir ? dir : "/tmp", O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
            if (data_fd >= 0) transfer = "file";
#endif
            if (data_fd < 0 && (data_fd = ::memfd_create("meshbrep-tetgen", MFD_CLOEXEC)) >= 0) transfer = "memfd";
        }
    }
    void close_reading_ends() {
        ::close(fds[0]);
        if (data_fd >= 0) ::close(data_fd);
    }
    // Everything TetGen printed; closes the log file.
    std::string take_log() {
        std::string log;
        std::fflush(log_file);
        std::rewind(log_file);
        char tmp[4096];
        std::size_t k;
        while ((k = std::fread(tmp, 1, sizeof tmp, log_file)) > 0) log.append(tmp, k);
        std::fclose(log_file);
        return log;
    }
};

// Children that sent a complete result and are left to exit on their own: their exit (unmapping
// TetGen's memory) need not hold the caller up. They are reaped without waiting before the next
// fork and by later calls, not on a thread: a thread alive at a fork (one exiting holds the
// allocator's locks on its way out) can leave the child's allocator locked for ever.
std::mutex finished_mutex;
std::vector<pid_t> finished;

void reap_finished() {
    const std::lock_guard<std::mutex> lock(finished_mutex);
    std::erase_if(finished, [](pid_t pid) {
        int st = 0;
        pid_t r;
        while ((r = ::waitpid(pid, &st, WNOHANG)) < 0 && errno == EINTR) {
        }
        return r != 0;  // reaped, or no longer ours to wait for
    });
}

// Forks; the child runs TetGen (child_run never returns) with at most `memory_budget` bytes more
// address space than it starts with (0: no limit), the parent gets the pid.
pid_t fork_tetgen(const Plc& plc, const UsedPoints& u, const std::string& switches, std::uint64_t memory_budget,
                  Channel& ch) {
    std::fflush(stdout);
    std::fflush(stderr);
    reap_finished();
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(ch.fds[0]);
        ::close(ch.fds[1]);
        if (ch.data_fd >= 0) ::close(ch.data_fd);
        std::fclose(ch.log_file);
        throw TetgenError(-1, std::string("cannot fork: ") + std::strerror(errno));
    }
    if (pid == 0) {
        // The caller's crash handlers (test frameworks, ...) must not run in the child.
        for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, SIG_DFL);
        limit_child_memory(memory_budget, ch.fds[1]);
        ::close(ch.fds[0]);
        ::dup2(fileno(ch.log_file), 1);
        ::dup2(fileno(ch.log_file), 2);
        child_run(plc, u.used, u.local, switches, ch.fds[1], ch.data_fd);
    }
    ::close(ch.fds[1]);
    return pid;
}

// What came back from the child: its header, whether the arrays arrived whole, and the first
// index out of range in them.
struct Received {
    Header h;
    bool have_header = false;
    bool complete = false;
    const char* bad_index = nullptr;
};

// Reads the header, then the arrays straight into the places `place` gives; `abandon` stops the
// child when `place` throws.
Received receive(Channel& ch, detail::TetgenRun& out,
                 const std::function<detail::TetgenArrays(const detail::TetgenCounts&)>& place,
                 const std::function<void()>& abandon) {
    Received r;
    Header& h = r.h;
    bool from_file = false;
    std::uint64_t data_offset = 0;
    auto read_exact = [&](void* dst, std::size_t n, bool header = false) {
        char* p = static_cast<char*>(dst);
        while (n > 0) {
            const ssize_t k = from_file && !header ? ::pread(ch.data_fd, p, n, off_t(data_offset)) : ::read(ch.fds[0], p, n);
            if (k < 0 && errno == EINTR) continue;
            if (k <= 0) return false;
            p += k;
            n -= std::size_t(k);
            if (!header) data_offset += std::uint64_t(k);
        }
        return true;
    };
    r.have_header = read_exact(&h, sizeof h, true);
    constexpr std::uint64_t kMax = std::uint64_t(1) << 31;
    if (!(r.have_header && h.status == 0 && h.points < kMax && h.tets < kMax && h.triangles < kMax && h.attributes < 64))
        return r;
    from_file = ch.data_fd >= 0 && !h.on_pipe;
    out.transfer = from_file ? ch.transfer : "pipe";
    out.counts = {std::size_t(h.points), std::size_t(h.tets), std::size_t(h.attributes), std::size_t(h.triangles)};
    detail::TetgenArrays a;
    try {
        a = place(out.counts);
    } catch (...) {
        abandon();
        throw;
    }
    r.complete = read_exact(a.points, sizeof(double) * 3 * h.points) &&
                 read_exact(a.tets, sizeof(std::uint32_t) * 4 * h.tets) &&
                 read_exact(a.attributes, sizeof(double) * h.attributes * h.tets) &&
                 read_exact(a.triangles, sizeof(std::uint32_t) * 3 * h.triangles) &&
                 read_exact(a.markers, sizeof(int) * h.triangles);
    if (r.complete) {
        // Indices in range (one pass each, the maximum first: no branch per index).
        auto max_of = [](const void* v, std::size_t n) {
            const auto* x = static_cast<const std::uint32_t*>(v);
            std::uint32_t m = 0;
            for (std::size_t i = 0; i < n; ++i) m = std::max(m, x[i]);
            return m;
        };
        if (h.tets && max_of(a.tets, 4 * h.tets) >= h.points)
            r.bad_index = "TetGen returned a tet with a vertex out of range";
        else if (h.triangles && max_of(a.triangles, 3 * h.triangles) >= h.points)
            r.bad_index = "TetGen returned a triangle with a vertex out of range";
    }
    return r;
}

// The child's exit status; 0 after a complete result, whose exit is not waited for.
int reap(pid_t pid, bool complete) {
    int status = 0;
    if (complete) {
        {
            const std::lock_guard<std::mutex> lock(finished_mutex);
            finished.push_back(pid);
        }
        reap_finished();
    } else {
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
    }
    return status;
}

// The TetgenError for a run without a complete result, with TetGen's last words.
[[noreturn]] void throw_failure(const Received& r, int status, const std::string& log, std::uint64_t memory_budget) {
    const std::string words = last_words(log);
    auto with_words = [&](std::string what) { return words.empty() ? what : what + " (TetGen: " + words + ")"; };
    if (r.have_header && r.h.status == 3) {
        char gb[32];
        std::snprintf(gb, sizeof gb, "%.2g GB", double(memory_budget) / double(1ull << 30));
        throw detail::TetgenMemoryLimit(1, std::string("TetGen ran out of the memory it was given (") + gb + ")");
    }
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        throw TetgenError(-1, with_words("TetGen crashed (signal " + std::to_string(sig) + ", " + strsignal(sig) +
                                         "; TetGen 1.5.0 also crashes this way when it stops on an error)"));
    }
    if (r.have_header && r.h.status == 1) throw TetgenError(r.h.code, with_words(tetgen_reason(r.h.code)));
    if (r.have_header && r.h.status == 2) throw TetgenError(-1, with_words("TetGen failed with an unknown exception"));
    throw TetgenError(-1, with_words("TetGen stopped without a complete result (exit status " +
                                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")"));
}

}  // namespace

namespace detail {

TetgenRun run_tetgen_into(const Plc& plc, const std::string& switches, const std::function<void(int pid)>& started,
                          const std::function<TetgenArrays(const TetgenCounts&)>& place, std::uint64_t memory_budget) {
    const Stopwatch since_start;
    UsedPoints u = used_points(plc);
    Channel ch;
    const pid_t pid = fork_tetgen(plc, u, switches, memory_budget, ch);
    // When this side fails (the callback throws, no memory): stop and reap the child, free ours.
    auto abandon_child = [&] {
        ::kill(pid, SIGKILL);
        while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
        }
        ch.close_reading_ends();
        std::fclose(ch.log_file);
    };
    if (started) {
        try {
            started(int(pid));
        } catch (...) {
            abandon_child();
            throw;
        }
    }
#ifdef F_SETPIPE_SZ
    ::fcntl(ch.fds[0], F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups for a big result; the default if refused
#endif
    TetgenRun out;
    const Received r = receive(ch, out, place, abandon_child);
    ch.close_reading_ends();
    const int status = reap(pid, r.complete);
    std::string log = ch.take_log();
    if (!r.complete) throw_failure(r, status, log, memory_budget);
    if (r.bad_index) throw TetgenError(-1, r.bad_index);
    out.log = std::move(log);
    out.peak_resident = r.h.peak_resident;
    out.timings.tetgen = r.h.seconds;
    out.timings.tetgen_cpu = r.h.cpu_seconds;
    out.input_point = std::move(u.used);
    out.timings.total = since_start.seconds();
    return out;
}

}  // namespace detail

TetgenMesh run_tetgen(const Plc& plc, const std::string& switches, const std::function<void(int pid)>& started) {
    TetgenMesh out;
    std::vector<double> attr;
    detail::TetgenRun run = detail::run_tetgen_into(plc, switches, started, [&](const detail::TetgenCounts& n) {
        out.points = io::big_vector<Point>(n.points);
        out.tets = io::big_vector<std::array<std::uint32_t, 4>>(n.tets);
        out.triangles = io::big_vector<std::array<std::uint32_t, 3>>(n.triangles);
        out.triangle_marker = io::big_vector<int>(n.triangles);
        attr = io::big_vector<double>(n.attributes * n.tets);
        return detail::TetgenArrays{out.points.data(), out.tets.data(), attr.data(), out.triangles.data(),
                                    out.triangle_marker.data()};
    });
    const std::size_t na = run.counts.attributes, nt = run.counts.tets;
    if (na == 1) out.tet_attribute = std::move(attr);
    else {
        out.tet_attribute.assign(nt, 0.0);
        for (std::size_t t = 0; na > 0 && t < nt; ++t) out.tet_attribute[t] = attr[t * na];
    }
    out.input_point = std::move(run.input_point);
    out.log = std::move(run.log);
    out.timings = run.timings;
    return out;
}

}  // namespace meshbrep
