#pragma once
// Safe lookup of the texture files a .3ds names (docs/GLTF.md §2 "Textures" states the rules for
// users; the glTF writer and the previewer both resolve through here, so they show the same
// images).
//
// Old files store DOS 8.3 names, often upper case ("TEST.PNG", "UVTRANSF.PNG") while the file on
// disk differs in case or was never truncated ("test.png", "UVTransformTestImg.png"); asset trees
// keep their images in a folder beside the models (`models/` next to `textures/medres/`); some
// exporters cut the stored name to 12 characters ("crate-base.b" for "crate-base.png").
//
// In one folder, a name matches, in this order (the first rule that finds an image wins):
//   1. as written,
//   2. case-insensitively (ASCII), component by component,
//   3. by its 8.3 form: a file whose name, cut to 8 characters of base and 3 of extension, equals
//      the name case-insensitively; a "PREFIX~N" base matches any base starting with PREFIX
//      (Windows short names),
//   4. as a cut name: when the last component is 12 characters long or has an extension shorter
//      than the file's ("STONE.TI" for "stone.tiff"), and it is (case-insensitively) the start of exactly one
//      image's name in that folder.
// Within a rule several files (names differing only in case): the first in byte order.
// Only files that look like images count (sniffImage: the header of a format OpenImageIO reads);
// a text file named "wood.png" is passed over.
//
// The folders are searched in steps; the first step with a match stops the search:
//   (a) the model's folder;
//   (b) its subfolders, depth ≤ 2;
//   (c) the conventional texture folders beside the model's folder: each sibling folder named
//       textures, texture, maps, images, bitmaps or tex (any case) and its subfolders, depth ≤ 2;
//   (d) in tree mode, every folder of the input tree; then each extra folder (--texture-path) and
//       its subfolders, depth ≤ 2, one extra folder at a time.
// Several matches in one step: the nearest folder (fewest steps from the model's folder: down
// into subfolders, or up to a common folder and down again) wins, then the largest image file
// (bytes), then the first path in byte order; the message names the choice.
//
// Refused (with a reason, never looked up): an empty name, a NUL byte, an absolute path
// ("/x", "\\x"), a drive letter ("C:..."), a ".." component. Relative sub-folders are allowed
// with '/' or '\' as separator ("maps\\wood.jpg"). Each folder is searched within a root (the
// model's folder for (a) and (b), the sibling folder for (c), the tree or the extra folder for
// (d)); a match whose canonical path (symlinks resolved) is not inside its root is refused, and
// the searches never descend into a symbolic link to a folder, so nothing outside the roots is
// read.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// The name rules (2–4 below) and the image test the lookup applies.
#include "core/image_sniff.h"
#include "core/name_match.h"

namespace p3ds {

struct TextureLookup {
  std::optional<std::filesystem::path> path;  // the file found, when found
  bool refused = false;                       // unsafe name, or the only match leads outside its root
  // Why nothing was found, or how it was found when not as written in the model's folder
  // ("texture 'X.TGA' found in ../textures/medres as 'x.tga' (1 of 3 candidates: the nearest
  // folder, the largest image)"); empty for a plain match.
  std::string message;
  std::string format;  // sniffImage's format name of the file found ("PNG", "TGA", ...)
};

struct TextureSearch {
  std::filesystem::path model_dir;                // the model's folder ("" means ".")
  std::filesystem::path tree_root;                // tree mode: the input tree; empty otherwise
  std::vector<std::filesystem::path> extra_dirs;  // --texture-path folders, in order
};

TextureLookup findTexture(std::string_view name, const TextureSearch& search);
// findTexture with folders[0] as the model's folder and the others as extra folders (no tree).
TextureLookup resolveTexture(std::string_view name, const std::vector<std::filesystem::path>& folders);

}  // namespace p3ds
