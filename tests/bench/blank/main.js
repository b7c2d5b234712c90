// The start-up baseline: a Vite page whose module does next to nothing.
document.getElementById("blank").dataset.ready = "1";
