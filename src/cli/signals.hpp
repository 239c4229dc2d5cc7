// The CLI's answer to SIGBUS: the input files are mapped (io::FileBytes), and a file that another
// program truncates while it is read makes the next read of its lost pages raise SIGBUS. The
// handler turns that into the CLI's one-line error naming the file, and exit status 1.
#pragma once

namespace meshbrep::cli {

void install_mapped_file_guard();

}  // namespace meshbrep::cli
