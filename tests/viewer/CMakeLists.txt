# Browser tests of `phong3ds view` (viewer_test.mjs): headless Chromium (Debian's chromium) and,
# for the part `firefox`, headless Firefox (Debian's firefox-esr, with an Xvfb the part starts),
# driven by puppeteer-core from tests/js/node_modules, one CTest test per part. A part skips
# (77) without node, its browser, puppeteer-core or the corpus it reads, unless P3DS_REQUIRE_CORPUS
# (as CI builds: there a skip is a failure).
foreach(part corpus pixels law gloss gallery offline serve frames lights firefox)
  add_test(NAME viewer_browser_${part}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_viewer_test.sh
                   --phong3ds $<TARGET_FILE:phong3ds> --gltf $<TARGET_FILE:3ds2gltf> --corpus ${P3DS_CORPUS_DIR}
                   --fixtures $<TARGET_FILE:gltf_make_fixtures>
                   --figures ${PROJECT_SOURCE_DIR}/samples/figures --out ${CMAKE_CURRENT_BINARY_DIR}/${part}
                   --part ${part})
  set_tests_properties(viewer_browser_${part} PROPERTIES TIMEOUT 900 LABELS "browser;no_sanitize")
  p3ds_skip_return_code(viewer_browser_${part})
endforeach()
