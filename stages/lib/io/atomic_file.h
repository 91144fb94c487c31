// Outputs are written to a temporary file beside the target and renamed into place, so a
// reader (or make) never sees a half-written file.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace io {

// The temporary name used for `target` while it is being written.
std::filesystem::path temporary_path(const std::filesystem::path& target);

// Writes `text` to `target` atomically; throws RunError on failure (e.g. a full disk).
void write_text_atomic(const std::filesystem::path& target, const std::string& text);

// Renames a finished temporary file into place (fsync first); throws RunError on failure.
void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& target);

// Throws InputError when the directory of `target` cannot be created or written.
void require_writable_parent(const std::filesystem::path& target);

// The folder `csv_folder` beside `target` where a stage writes the CSVs of its target, after
// require_writable_parent of both (`csv_file` names one of the CSVs, for the message).
std::filesystem::path csv_folder_beside(const std::filesystem::path& target,
                                        const std::string& csv_folder, const std::string& csv_file);

}  // namespace io

namespace io {
// Binary variants for checkpoints: atomic write, and a whole-file read (InputError if missing).
void write_bytes_atomic(const std::filesystem::path& target, const std::vector<char>& bytes);
std::vector<char> read_bytes(const std::filesystem::path& file);
}  // namespace io
