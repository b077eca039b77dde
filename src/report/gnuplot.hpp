// Figures through gnuplot (Debian's gnuplot-nox, pngcairo terminal): armfit writes a script
// with its data inline and lets an established plotting engine draw it.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace armfit {

/// Data for gnuplot's inline datablock `$name << EOD ... EOD`: one row per sample, columns
/// as given. Non-finite values are written as NaN, which gnuplot leaves out of the line.
std::string gnuplot_datablock(const std::string& name, const std::vector<std::vector<double>>& columns);

/// A gnuplot string expression whose value is exactly `text`, for any bytes: text from input
/// files (a subject's name, a recording's file name, a reason) is data, never code. Printable
/// runs go in single quotes, where gnuplot substitutes nothing (no `command`, no `@macro`, no
/// escapes); control bytes (newline included) and single quotes become octal escapes in
/// double quotes; several pieces are joined as ('a'."\012".'b'). The result holds no newline, so it cannot end the
/// command. NUL, which a gnuplot string cannot hold, becomes U+FFFD.
std::string gnuplot_quote(std::string_view text);

/// Runs gnuplot on `script` (which must not set the terminal or output: this function sets
/// a pngcairo terminal of width x height pixels) and writes the PNG atomically to `png`
/// (drawn to a temporary `.NAME.PID.png.tmp`, checked complete from its signature to its
/// IEND chunk, fsynced, renamed into place). gnuplot runs in a process group of its own, so
/// that a Ctrl-C or a signal to armfit's group leaves the figure to finish. Throws
/// std::runtime_error with gnuplot's own message when gnuplot is missing or fails, and naming
/// the file when the image is incomplete (a full disk). Afterwards removes such temporaries
/// in the same folder whose PID no longer runs.
void render_png(const std::string& script, const std::filesystem::path& png, int width = 1000,
                int height = 650);

}  // namespace armfit
