// What the UI asks of the platform for files, links and pictures. The UI never calls the
// browser or the file system itself: each target implements this (web: downloads, file
// picker, clipboard, URL fragment; desktop: files next to the program) and answers
// asynchronous requests through App::openFileText / App::openLink.
#pragma once

#include <string>

namespace fivebar::ui {

class PlatformServices {
 public:
  virtual ~PlatformServices() = default;
  // Offers `text` to the user as a file (a download in the browser, a file natively).
  // Returns a short description of where it went ("" on failure).
  virtual std::string saveText(const std::string& fileName, const std::string& mime, const std::string& text) = 0;
  // Asks the user for a text file; the answer arrives later through App::openFileText.
  // `pathHint` is the path typed in the UI (natively the file is read from it at once).
  virtual bool requestOpenFile(const std::string& pathHint) = 0;
  virtual bool copyText(const std::string& text) = 0;
  // Puts the permalink fragment ("#v1=…") in the page's address (web only).
  virtual void showLink(const std::string& fragment) = 0;
  // The full link for a fragment (web: origin + path + fragment).
  virtual std::string linkFor(const std::string& fragment) = 0;
  // Saves the next drawn frame as PNG.
  virtual void requestPng(const std::string& fileName) = 0;
  // A small remembered setting (web: localStorage; elsewhere nothing is remembered and
  // loadSetting returns `fallback`). Used for the dismissed welcome card (issue 13).
  virtual bool remembersSettings() const { return false; }
  virtual std::string loadSetting(const std::string& /*key*/, const std::string& fallback) { return fallback; }
  virtual void saveSetting(const std::string& /*key*/, const std::string& /*value*/) {}
  // issue 17: recording what the screen shows as a video (web: MediaRecorder on the canvas).
  // "" when it can record, else a short reason shown to the user.
  virtual std::string recordingUnsupported() const {
    return "video recording is in the browser (headless: render --video)";
  }
  virtual bool startRecording(double /*fps*/) { return false; }
  // Stops; the video is offered as a file named `fileName`.
  virtual void stopRecording(const std::string& /*fileName*/) {}
  // Languages (issue 12): the one the address asks for (web: ?lang=es; "" = none), the
  // user's own (web: navigator.language, "es-ES"; "" = unknown), and the language the UI shows
  // now (web: <html lang>, for screen readers).
  virtual std::string urlLanguage() const { return ""; }
  virtual std::string systemLanguage() const { return ""; }
  virtual void showLanguage(const std::string& /*code*/) {}
  // Screen readers (web: a polite live region, and the canvas' text description).
  virtual void announce(const std::string& /*text*/) {}
  virtual void describeState(const std::string& /*text*/) {}
};

}  // namespace fivebar::ui
