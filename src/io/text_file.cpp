#include "io/text_file.h"

#include "io/atomic_file.h"
#include "util/error.h"

#include <fstream>

namespace vlf {

void writeTextFile(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  {
    std::ofstream out(file.temporary(), std::ios::binary);
    out.write(content.data(), std::streamsize(content.size()));
    if (!out) throw InputError("cannot write " + path.string() + ": write failed");
  }
  file.commit();
}

} // namespace vlf
