// hypersphere's layout (style.css): the view across the card, the controls in two columns under it.
// It styles the host's own elements, which are on the page before the view loads, so it comes with
// the model (loadStyles, awaited before the first paint) rather than with the view.
import './style.css';
