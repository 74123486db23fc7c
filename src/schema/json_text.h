#pragma once
// Text for JSON documents from .3ds bytes. Names in a .3ds are arbitrary bytes; JSON text must be
// UTF-8 (and nlohmann's dump throws on anything else). jsonText keeps valid UTF-8 sequences and
// reads every other byte as Latin-1 (3D Studio-era names are code-page text: "Mat\xE9riau"
// becomes "Matériau"). Valid UTF-8 input is returned unchanged.
#include <string>
#include <string_view>

namespace p3ds {

std::string jsonText(std::string_view bytes);

}  // namespace p3ds
