// The page on paper, where print.css cannot do it alone. The stage draws every view on one canvas laid over the
// page where the page is scrolled to (stage.ts), and only the views on screen: a printout captures none of that
// where the figures are. So just before the page prints, each mounted pane's current picture is copied into a 2D
// canvas of its own inside the pane's element, where it prints with the figure (print.css hides the stage's layer);
// and every box that would scroll sideways (a wide equation) is set smaller until its content fits, since paper
// does not scroll. After printing both are undone. A 2D canvas rather than an <img>: it holds its pixels as soon as
// they are drawn, while an image's data URL may still be decoding when the browser lays out the page to print.
import { currentPalette } from './palette.ts';

/** One pane's picture, drawn just now on the stage's canvas: copy it at once, as the canvas keeps no drawing past
 * the task that drew it (preserveDrawingBuffer is off). */
export interface PanePicture {
  /** The pane's element in the page. */
  readonly element: HTMLElement;
  /** The canvas that holds the picture, and where on it (device pixels from its top left). */
  readonly source: HTMLCanvasElement;
  readonly sx: number;
  readonly sy: number;
  readonly width: number;
  readonly height: number;
  /** Where the picture goes in the element, as shares of its height: below the strip an inset's caption takes. */
  readonly top: number;
  readonly share: number;
}

/** Draws every mounted pane, handing each picture to `take` before the next is drawn. */
export type DrawEachPane = (take: (picture: PanePicture) => void) => void;

const PICTURE_CLASS = 'print-picture';

/** A picture copied at once into a 2D canvas of its size, on `background` if given (else clear where the scene drew
 * nothing, as on the stage's canvas). */
export function pictureCanvas(picture: PanePicture, background?: string): HTMLCanvasElement {
  const copy = document.createElement('canvas');
  copy.width = picture.width;
  copy.height = picture.height;
  const context = copy.getContext('2d');
  if (context) {
    if (background) {
      context.fillStyle = background;
      context.fillRect(0, 0, copy.width, copy.height);
    }
    context.drawImage(picture.source, picture.sx, picture.sy, picture.width, picture.height, 0, 0, copy.width, copy.height);
  }
  return copy;
}

function copyOf(picture: PanePicture): HTMLCanvasElement {
  // The views are drawn on a clear canvas over the card: on paper the card is white, so the picture brings the
  // background its colours were chosen against.
  const copy = pictureCanvas(picture, currentPalette().background);
  copy.className = PICTURE_CLASS;
  copy.setAttribute('aria-hidden', 'true');
  copy.style.top = `${100 * picture.top}%`;
  copy.style.height = `${100 * picture.share}%`;
  return copy;
}

function removeCopies(): void {
  for (const old of document.querySelectorAll(`canvas.${PICTURE_CLASS}`)) old.remove();
}

/** Boxes set smaller for paper, with the font size each had in its own style before. */
const shrunk = new Map<HTMLElement, string>();
/** A box is not set smaller than this share of its size: past it, a formula is cut rather than unreadable. */
const LEAST_SCALE = 0.5;

/** The boxes of the page that scroll sideways (overflow-x auto or scroll; MathML inside them is not looked into). */
function sidewaysBoxes(): HTMLElement[] {
  return [...document.querySelectorAll<HTMLElement>('main :not(math, math *, svg, svg *)')].filter((el) => {
    const overflow = getComputedStyle(el).overflowX;
    return overflow === 'auto' || overflow === 'scroll';
  });
}

/** Sets a box's type smaller until what it holds fits its width (a formula's width follows its font size; a few
 * passes take up what does not scale with it, such as borders). */
function fitWidth(box: HTMLElement): void {
  const own = box.style.fontSize;
  const size = parseFloat(getComputedStyle(box).fontSize);
  let scale = 1;
  for (let pass = 0; pass < 3 && box.scrollWidth > box.clientWidth + 1 && box.clientWidth > 0 && scale > LEAST_SCALE; pass++) {
    scale = Math.max(LEAST_SCALE, scale * (box.clientWidth / box.scrollWidth) * 0.99);
    box.style.fontSize = `${(size * scale).toFixed(2)}px`;
  }
  if (scale < 1) shrunk.set(box, own);
}

function fitWideBoxes(): void {
  for (const box of sidewaysBoxes()) if (!shrunk.has(box)) fitWidth(box);
}

function unfitWideBoxes(): void {
  for (const [box, own] of shrunk) box.style.fontSize = own;
  shrunk.clear();
}

function putCopies(drawEachPane: DrawEachPane): void {
  removeCopies();
  drawEachPane((picture) => picture.element.append(copyOf(picture)));
}

/** Readies the page for paper: the wide boxes fitted (only once the print layout holds: before it, the page still
 * has the screen's widths), then, the figures' layout final, the panes' pictures copied in at their sizes. */
function beforePrint(drawEachPane: DrawEachPane, printLayout: boolean): void {
  if (printLayout) fitWideBoxes();
  putCopies(drawEachPane);
}

function afterPrint(): void {
  removeCopies();
  unfitWideBoxes();
}

/** Puts the panes' pictures in the page for printing, fits its wide boxes, and undoes both afterwards. Both the
 * print events and the print media query are watched: a browser that prints sends the events and switches the
 * media (so readying twice must be harmless), while a page shown as printed (print preview in the developer tools,
 * a test) only switches the media. */
export function printPictures(drawEachPane: DrawEachPane): void {
  const print = (printMedia ??= matchMedia('print'));
  window.addEventListener('beforeprint', () => beforePrint(drawEachPane, print.matches));
  window.addEventListener('afterprint', afterPrint);
  print.addEventListener('change', () => (print.matches ? beforePrint(drawEachPane, true) : afterPrint()));
}

/** Held for the page's life, as the listener's list. */
let printMedia: MediaQueryList | undefined;
