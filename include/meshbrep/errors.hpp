// The few typed exceptions of the API boundary (STYLE.md). Defects found in data are reported as
// values; these are thrown when a result cannot be produced.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace meshbrep {

// A file that cannot be read: names the file and, where there is one, the line (0: none).
class IoError : public std::runtime_error {
public:
    IoError(std::string file, std::uint64_t line, const std::string& what)
        : std::runtime_error(format(file, line, what)), file_(std::move(file)), line_(line) {}
    const std::string& file() const { return file_; }
    std::uint64_t line() const { return line_; }

private:
    static std::string format(const std::string& file, std::uint64_t line, const std::string& what) {
        return line ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what;
    }
    std::string file_;
    std::uint64_t line_;
};

// Input that was read but whose topology or geometry cannot give a valid result.
class InvalidInput : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// TetGen failed (its int code, or -1 when it crashed/aborted).
class TetgenError : public std::runtime_error {
public:
    TetgenError(int code, const std::string& what) : std::runtime_error(what), code_(code) {}
    int code() const { return code_; }

private:
    int code_;
};

// TetGen gave a mesh, but the mesh fails remesh's verification: the problems, each naming the
// TFs / TRs / tets at fault (RemeshReport::problems), joined in the message.
class RemeshError : public std::runtime_error {
public:
    RemeshError(const std::string& what, std::vector<std::string> problems)
        : std::runtime_error(what), problems_(std::move(problems)) {}
    const std::vector<std::string>& problems() const { return problems_; }

private:
    std::vector<std::string> problems_;
};

}  // namespace meshbrep
