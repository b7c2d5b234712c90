// The entry of dist/quintic-hermite-applet.js: registers the element and exports nothing, so the
// one file runs as a classic <script src defer> (file://, MkDocs' extra_javascript, an LMS editor)
// and as type="module" alike. The class is customElements.get("quintic-hermite-applet").
import "./register";
