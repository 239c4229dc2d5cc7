// Readers not written yet. Each reader's author removes its function from here.
#include "io/readers.hpp"
#include "meshbrep/errors.hpp"

namespace meshbrep::io {

#define MESHBREP_PENDING(fn) \
    MeshInput fn(const std::string& file, std::string_view, const ReadOptions&) { throw IoError(file, 0, #fn " pending"); }

MESHBREP_PENDING(read_abaqus)
MESHBREP_PENDING(read_tetgen)

}  // namespace meshbrep::io
