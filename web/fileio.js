// Five-Bar Lab file and link glue: plain global functions the app calls through EM_JS or
// Module.ccall (web/index.html loads this file before boot.js; no inline script, CSP 'self').
// User text (scenario files, links, file names) is only ever handled as data: it goes into
// Blobs, text properties and the app's own strict parsers, never into HTML or code.
//
//   fivebarDownloadText(fileName, text, mimeType)  → bool   save text as a download
//   fivebarSaveCanvasPng(fileName)                 → bool   the canvas as PNG (call right after
//                                                           a frame is drawn, same task)
//   fivebarPickTextFile(accept, callback, maxBytes) → bool  open a file picker; later
//        callback(fileName, text, error): error '' on success, text '' on failure
//   fivebarCopyText(text, callback)                → Promise<bool>  clipboard, with a fallback;
//        callback(ok) optional
//   fivebarCurrentFragment()                       → string location.hash ('' or '#…')
//   fivebarSetFragment(fragment)                   replace the URL fragment, no history entry,
//                                                  no hashchange event
//   fivebarLinkForFragment(fragment)               → string the page URL with that fragment
//   fivebarSetFragmentHandler(handler)             who gets hashchange fragments
//   fivebarRecorderSupport()                       → string '' when the canvas can be recorded
//                                                  (MediaRecorder, WebM), else why not
//   fivebarStartRecording(fps)                     → bool  record the canvas as WebM
//   fivebarStopRecording(fileName)                 stop; the video is offered as a download
//                                                  (fivebarLastRecording: name, size, type, seconds)
// A callback/handler is a JS function or the name of an exported C function
// (EXPORTED_FUNCTIONS "_name"), called as Module.ccall(name, null, [types], [args]):
//   picker: (string fileName, string text, string error); copy: (number ok); fragment: (string).
// Default fragment handler: 'fivebar_open_link' if the app exports it, else the fragment waits
// in fivebarPendingFragment until a handler is set.
'use strict';
(function () {
  var kMaxFileBytes = 1048576;  // as kMaxScenarioBytes: larger files are not scenarios
  var kMaxNameLength = 120;
  var fragmentHandler = 'fivebar_open_link';
  window.fivebarPendingFragment = null;

  function call(target, types, args) {
    try {
      if (typeof target === 'function') return target.apply(null, args);
      if (typeof target === 'string' && target && window.Module &&
          typeof Module['_' + target] === 'function' && typeof Module.ccall === 'function') {
        return Module.ccall(target, null, types, args);
      }
    } catch (e) {
      console.warn('fivebar: callback failed: ' + e);
    }
    return undefined;
  }
  function canCall(target) {
    return typeof target === 'function' ||
           (typeof target === 'string' && !!window.Module && typeof Module['_' + target] === 'function');
  }

  // A safe download name: no path, no control or reserved characters, bounded length.
  function safeName(name, fallback) {
    var s = String(name == null ? '' : name).replace(/[\u0000-\u001f\u007f\/\\:*?"<>|]+/g, '_')
                                            .replace(/^[.\s]+/, '').slice(0, kMaxNameLength);
    return s || fallback;
  }

  function downloadBlob(fileName, blob) {
    var url = URL.createObjectURL(blob);
    var a = document.createElement('a');
    a.href = url;
    a.download = fileName;
    a.rel = 'noopener';
    a.style.display = 'none';
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(function () { URL.revokeObjectURL(url); }, 30000);
  }

  window.fivebarDownloadText = function (fileName, text, mimeType) {
    try {
      var type = /^[\w.+-]+\/[\w.+-]+$/.test(String(mimeType || '')) ? String(mimeType) : 'text/plain';
      downloadBlob(safeName(fileName, 'fivebar.txt'), new Blob([String(text)], { type: type + ';charset=utf-8' }));
      return true;
    } catch (e) {
      console.warn('fivebar: download failed: ' + e);
      return false;
    }
  };

  window.fivebarSaveCanvasPng = function (fileName) {
    var canvas = document.getElementById('canvas');
    if (!canvas || typeof canvas.toBlob !== 'function') return false;
    var name = safeName(fileName, 'fivebar.png');
    try {
      canvas.toBlob(function (blob) {
        if (blob) downloadBlob(name, blob);
        else console.warn('fivebar: the canvas gave no PNG');
      }, 'image/png');
      return true;
    } catch (e) {
      console.warn('fivebar: PNG export failed: ' + e);
      return false;
    }
  };

  window.fivebarPickTextFile = function (accept, callback, maxBytes) {
    var limit = Number(maxBytes) > 0 ? Number(maxBytes) : kMaxFileBytes;
    var input = document.createElement('input');
    input.type = 'file';
    input.accept = String(accept || '.json,application/json');
    input.style.display = 'none';
    input.addEventListener('change', function () {
      var file = input.files && input.files[0];
      input.remove();
      if (!file) return;
      var name = safeName(file.name, 'file');
      if (file.size > limit) {
        call(callback, ['string', 'string', 'string'],
             [name, '', 'the file is too large: ' + file.size + ' bytes > ' + limit]);
        return;
      }
      var reader = new FileReader();
      reader.onload = function () {
        call(callback, ['string', 'string', 'string'], [name, String(reader.result), '']);
      };
      reader.onerror = function () {
        call(callback, ['string', 'string', 'string'], [name, '', 'the file could not be read']);
      };
      reader.readAsText(file);
    });
    document.body.appendChild(input);
    input.click();
    return true;
  };

  function copyFallback(text) {
    var area = document.createElement('textarea');
    area.value = text;  // a property: never parsed as HTML
    area.setAttribute('readonly', '');
    area.style.position = 'fixed';
    area.style.left = '-10000px';
    document.body.appendChild(area);
    area.select();
    var ok = false;
    try { ok = document.execCommand('copy'); } catch (e) { ok = false; }
    area.remove();
    var canvas = document.getElementById('canvas');
    if (canvas) canvas.focus();
    return ok;
  }

  window.fivebarCopyText = function (text, callback) {
    var s = String(text);
    var done = function (ok) { call(callback, ['number'], [ok ? 1 : 0]); return ok; };
    if (navigator.clipboard && typeof navigator.clipboard.writeText === 'function' && window.isSecureContext) {
      return navigator.clipboard.writeText(s).then(function () { return done(true); },
                                                   function () { return done(copyFallback(s)); });
    }
    return Promise.resolve(done(copyFallback(s)));
  };

  window.fivebarCurrentFragment = function () { return location.hash || ''; };

  // Small remembered settings (the dismissed welcome card). localStorage can throw (private
  // mode, storage disabled): then nothing is remembered and the app behaves as on a first visit.
  window.fivebarLoadSetting = function (key) {
    try { return window.localStorage.getItem('fivebar.' + String(key)); } catch (e) { return null; }
  };
  window.fivebarSaveSetting = function (key, value) {
    try { window.localStorage.setItem('fivebar.' + String(key), String(value)); return true; } catch (e) { return false; }
  };

  window.fivebarSetFragment = function (fragment) {
    var f = String(fragment || '');
    if (f && f.charAt(0) !== '#') f = '#' + f;
    try {
      history.replaceState(history.state, '', f || location.pathname + location.search);
    } catch (e) {
      console.warn('fivebar: cannot set the link: ' + e);
    }
  };

  window.fivebarLinkForFragment = function (fragment) {
    var f = String(fragment || '');
    if (f && f.charAt(0) !== '#') f = '#' + f;
    // Not location.origin + pathname: a file:// page (the single-file build) has origin "null".
    return location.href.replace(/#.*$/, '') + f;
  };

  function deliver(fragment) {
    if (canCall(fragmentHandler)) {
      window.fivebarPendingFragment = null;
      call(fragmentHandler, ['string'], [fragment]);
    } else {
      window.fivebarPendingFragment = fragment;
    }
  }

  window.fivebarSetFragmentHandler = function (handler) {
    fragmentHandler = handler;
    if (window.fivebarPendingFragment !== null) deliver(window.fivebarPendingFragment);
  };

  window.addEventListener('hashchange', function () { deliver(location.hash || ''); });

  // ---- recording the canvas (issue 17): the browser's own MediaRecorder, no library -----
  var kRecordBitsPerSecond = 6000000;  // sharp text and thin loci at 1280×800
  var recorder = null, chunks = [], recordStart = 0;
  window.fivebarLastRecording = null;

  function recorderType() {
    var types = ['video/webm;codecs=vp8', 'video/webm;codecs=vp9', 'video/webm'];  // VP8 first: cheaper to encode live
    for (var i = 0; i < types.length; i++) {
      try { if (MediaRecorder.isTypeSupported(types[i])) return types[i]; } catch (e) { /* next */ }
    }
    return '';
  }

  window.fivebarRecorderSupport = function () {
    var canvas = document.getElementById('canvas');
    if (typeof window.MediaRecorder !== 'function') return 'this browser cannot record video (no MediaRecorder)';
    if (!canvas || typeof canvas.captureStream !== 'function') return 'this browser cannot record the canvas (no captureStream)';
    if (!recorderType()) return 'this browser cannot record WebM video';
    return '';
  };

  window.fivebarStartRecording = function (fps) {
    if (window.fivebarRecorderSupport() !== '' || (recorder && recorder.state !== 'inactive')) return false;
    try {
      var stream = document.getElementById('canvas').captureStream(Number(fps) > 0 ? Number(fps) : 30);
      recorder = new MediaRecorder(stream, { mimeType: recorderType(), videoBitsPerSecond: kRecordBitsPerSecond });
      chunks = [];
      recorder.ondataavailable = function (e) { if (e.data && e.data.size > 0) chunks.push(e.data); };
      recorder.start(1000);  // a chunk a second: a long recording does not wait in one buffer
      recordStart = performance.now();
      return true;
    } catch (e) {
      console.warn('fivebar: recording failed to start: ' + e);
      recorder = null;
      return false;
    }
  };

  window.fivebarStopRecording = function (fileName) {
    if (!recorder || recorder.state === 'inactive') return false;
    var r = recorder, name = safeName(fileName, 'five-bar-lab.webm');
    recorder = null;
    r.onstop = function () {
      var blob = new Blob(chunks, { type: 'video/webm' });
      chunks = [];
      r.stream.getTracks().forEach(function (t) { t.stop(); });
      window.fivebarLastRecording = { name: name, size: blob.size, type: blob.type,
                                      seconds: (performance.now() - recordStart) / 1000, blob: blob };
      downloadBlob(name, blob);
    };
    r.stop();
    return true;
  };
})();
