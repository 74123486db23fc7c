#pragma once
// Text placed in HTML (element content and quoted attribute values) by the pages the project
// writes: the figures' index and tables, the viewer's page.
#include <string>
#include <string_view>

namespace p3ds {

// `s` with & < > " ' replaced by their character references (&amp; &lt; &gt; &quot; &#39;),
// so that it reads as text both inside an element and inside an attribute quoted with either
// quote. Every other byte is kept (UTF-8 passes through).
std::string htmlEscape(std::string_view s);

}  // namespace p3ds
