#pragma once
// Reader and writer of the Cu.EOS.ANNp format (article Appendix B, model.md §7.4).
//
// Layout written (and the one documented in README.md):
//   line 1   L
//   line 2   N1 ... NL
//   line 3   free text; we write the units there
//   weights  layer j = 2..L: one line per neuron k with a_jk,1 .. a_jk,N(j-1); empty line after each layer
//   one label line ("biases ...")
//   biases   layer j = 2..L: all N_j biases of the layer on one line; empty line after each layer
//   one label line ("min max ...")
//   N1 + NL lines "min max": inputs (rho, E) then outputs (P, T, K)
//   only for a net with a hidden activation other than the article's Leaky ReLU: one line
//   "hidden_activation NAME" (annsph's extension, model.md §7.4); no such line = Leaky ReLU, an
//   unknown NAME is a FILE:LINE error
// Numbers are printed with %.17g so that reading back gives the same doubles bit for bit.
//
// The reader accepts any whitespace, blank lines anywhere between sections, a layer's biases on
// one line or spread over several (one per line), and a skipped line that is itself blank.
#include <iosfwd>
#include <string>

#include "annsph/eos/ann_net.hpp"

namespace annsph::eos {

// The units line we write as line 3 (and assume when a file has no sidecar); ...Smooth for a net
// with the smooth hidden activation.
extern const char* const kAnnpUnitsLine;
extern const char* const kAnnpUnitsLineSmooth;

// `name` appears in error messages ("FILE:LINE: expected ...").
AnnNet read_annp(std::istream& in, const std::string& name);
AnnNet read_annp_file(const std::string& path);

// line3 empty: the units line that names the net's hidden activation.
void write_annp(std::ostream& out, const AnnNet& net, const std::string& line3 = "");
// Atomic: the old file survives a failed write.
void write_annp_file(const std::string& path, const AnnNet& net, const std::string& line3 = "");

}  // namespace annsph::eos
