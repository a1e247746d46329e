#pragma once
/// \file
/// SHA-256 digests (FIPS 180-4) of files and text, through OpenSSL's EVP interface: the
/// provenance of a result (which input file, which measurement file) and the identity of a
/// campaign that `ancat mc --resume` checks.

#include <filesystem>
#include <string>
#include <string_view>

namespace ancat::core {

/// Lower-case hexadecimal SHA-256 (64 characters) of `text`.
std::string sha256_hex(std::string_view text);

/// Lower-case hexadecimal SHA-256 of the file's bytes. Throws IoError when it cannot be read.
std::string sha256_hex_of_file(const std::filesystem::path& path);

}  // namespace ancat::core
