// A planted text with a character the font lacks (the lint must find it).
const char* kPlanted = "a ★ for the best run";
// a comment may say ★ freely
