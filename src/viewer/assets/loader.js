// The page's loader (classic script, runs before any module): every inlined module becomes a
// blob: URL behind an import map, every text asset (the shaders) goes to window.P3DS_ASSETS,
// then the entry module named by this script's data-entry runs. Nothing leaves the page.
(function () {
  'use strict';
  var self = document.currentScript;
  function bytes(b64) {
    var bin = atob(b64.trim());
    var u = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) u[i] = bin.charCodeAt(i);
    return u;
  }
  var imports = {};
  var texts = {};
  var blocks = document.querySelectorAll('script[data-module], script[data-asset]');
  for (var i = 0; i < blocks.length; i++) {
    var b = blocks[i];
    if (b.dataset.module) {
      imports[b.dataset.module] = URL.createObjectURL(new Blob([bytes(b.textContent)], {type: 'text/javascript'}));
    } else {
      texts[b.dataset.asset] = new TextDecoder().decode(bytes(b.textContent));
    }
  }
  window.P3DS_ASSETS = texts;
  window.P3DS_BYTES = bytes;
  var map = document.createElement('script');
  map.type = 'importmap';
  map.textContent = JSON.stringify({imports: imports});
  document.head.appendChild(map);
  var entry = document.createElement('script');
  entry.type = 'module';
  entry.textContent = 'import ' + JSON.stringify(self.dataset.entry) + ';';
  document.body.appendChild(entry);
})();
