// Whole-file loading for the readers: a file (gzip-compressed or not, by its magic bytes) becomes
// one in-memory buffer. Errors name the file: missing, a directory, unreadable, corrupt gzip.
#pragma once

#include <string>

namespace meshbrep::io {

// Reads PATH into memory, inflating it when it starts with the gzip magic. The inflated size is
// bounded (max_bytes) so a gzip bomb fails cleanly instead of exhausting memory.
std::string load_file(const std::string& path, std::size_t max_bytes = std::size_t(1) << 36);

// Lower-case extension without the dot, ignoring a trailing ".gz" ("a.msh.gz" -> "msh").
std::string extension_of(const std::string& path);

}  // namespace meshbrep::io
