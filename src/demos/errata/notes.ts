// Every erratum the article notes, in the paper's order: the one source of the notes in the text (an
// <aside class="erratum" data-erratum="<id>"></aside> in src/article/*.html is filled from here at build
// time, by scripts/prerender.ts), of the list under "The misprints, checked" (§5) that links to each
// note, and of the names the errata demo's "Show" menu gives its cards. A note is HTML with TeX in
// \( \) (each backslash written twice, as in every TeX string of the site's code), and reads after the
// tag "Erratum". The demo's model imports only the card names; the notes, plain data it does not use,
// stay out of its code. The module sits in the demo's folder so that the build bundles it with the
// demo's part of the article (in a chunk of its own, imported by that part alone, the bundler exported
// names it had not defined, and the demo failed to load).

/** The errata demo's cards (src/demos/errata/), each with the name its "Show" menu gives it. */
export const DEMO_CARD_NAMES = {
  eq1: 'Eq. 1, the third row',
  term1: '§5, the matrix of v(2q₀² − 1)',
  term2: '§5, the matrix of 2(q⃗·v)q⃗',
  term3: '§5, the label of the third matrix',
  final: '§5, the final matrix, first row',
  table1: 'Table 1, the arithmetic',
  closure: '§3, “closed under multiplication”',
  triple: '§3, the real part of Q p⃗ R',
  example: '§4, the worked example',
  table3: '§6, “the Simulation Algorithm of Table 1”',
} as const;
export type DemoCardId = keyof typeof DEMO_CARD_NAMES;

export interface Erratum {
  /** The note's id on the page is erratum-<id>. */
  readonly id: string;
  /** Where in the paper: its section, and the equation or table. */
  readonly where: string;
  /** A few words on what is wrong, after `where` in the list and in the note's accessible name. */
  readonly title: string;
  /** The errata demo's cards that show it (none: the note alone says it). */
  readonly cards: readonly DemoCardId[];
  /** The note's text, HTML with TeX. */
  readonly note: string;
}

/** Every erratum, in the order of the paper (and of the page). */
export const ERRATA: readonly Erratum[] = [
  {
    id: 'eq1-rows',
    where: '§1, eq. 1',
    title: 'the third row and the last row',
    cards: ['eq1'],
    note: `
    The paper prints the first two entries of the third row of eq. 1 as
    \\((1-c)u_x u_y - s\\,u_y\\) and \\((1-c)u_x u_z + s\\,u_x\\). They should read \\((1-c)u_x u_z - s\\,u_y\\) and
    \\((1-c)u_y u_z + s\\,u_x\\), as above (a rotation matrix of this kind is symmetric apart from the \\(s\\) terms, which
    change sign across the diagonal). The last row should read 0 0 0 1; one 0 is missing in print. The misprint is easy
    to miss. The two printed entries differ from the correct ones by \\((1-c)\\,u_x(u_y - u_z)\\) and
    \\((1-c)\\,u_z(u_x - u_y)\\), so the printed matrix is right when the axis lies along \\(i\\), \\(j\\) or \\(k\\) (two
    components are 0) or along \\(\\pm(1, 1, 1)\\) (all three are equal), and when \\(\\beta\\) is a whole number of turns
    (\\(c = 1\\)); for every other axis and angle it is wrong. That is why the preset “120° about (1, 1, 1)” above does
    not show it. The preset “The misprint at work” (120° about (1, −1, 1)) ticks “Also draw the F under eq. 1 as
    printed”. There the printed matrix sends \\(i\\) to 0, so its determinant is 0 and it squashes the F's thickness
    to nothing, and it stretches the F's bars, which lie along \\(j\\), by \\(\\sqrt2\\), while the stem keeps its length.`,
  },
  {
    id: 'eq1-euler',
    where: '§1, eq. 1',
    title: 'an axis–angle matrix, not Euler angles',
    cards: [],
    note: `
    Eq. 1 is an <em>axis–angle</em> matrix: one axis, one angle. <em>Euler
    angles</em> are something else: three angles of three successive turns about coordinate axes (for example about
    \\(i\\), then \\(j\\), then \\(k\\)). Gimbal lock, the loss of one degree of freedom when the middle turn is ±90°, belongs
    to Euler angles; the paper does not show them, and eq. 1 has no gimbal lock.`,
  },
  {
    id: 'table1',
    where: '§2, Table 1',
    title: 'the arithmetic',
    cards: ['table1'],
    note: `
    Table 1 computes \\(20^2\\) as 200 and so finds \\(|z_1 z_2|^2 = 514\\).
    The correct sum is \\(400 + 25 + 289 = 714\\). The product \\(-20 - 5i - 17j\\) and the other side, \\(41 \\cdot 74 =
    3034\\), are right, and so is the conclusion: \\(3034 \\ne 714\\).`,
  },
  {
    id: 'eq5',
    where: '§2.1, eq. 5',
    title: 'the j row',
    cards: [],
    note: `
    In the paper’s first, unsimplified line of eq. 5 the \\(j\\) row reads
    \\(jp_2q_0 + ji\\,p_2q_2 + jk\\,p_2q_2 + jk\\,p_2q_3\\). It should be \\(jp_2q_0 + ji\\,p_2q_1 + j^2p_2q_2 + jk\\,p_2q_3\\):
    the second term has \\(q_1\\), and the third is \\(j \\cdot j = -1\\). The simplified eq. 5, and eq. 6 below, are right.`,
  },
  {
    id: 'eq8',
    where: '§2.2, eq. 8',
    title: '“= 0”',
    cards: [],
    note: `
    The paper writes \\(N^2(q) = (q_0 - \\vec q)(q_0 + \\vec q) = 0\\). The
    “\\(= 0\\)” is a slip: the product is \\(q_0^2 + q_1^2 + q_2^2 + q_3^2\\), which is 0 only for the zero quaternion.`,
  },
  {
    id: 'closure',
    where: '§3',
    title: 'products of quaternions that are not pure',
    cards: ['closure'],
    note: `
    To set the first four orders aside, the paper says that “the set of
    quaternions except pure quaternions … are closed under multiplication”. That is false: \\((1 + i)(1 + i) =\\)<wbr>\\(1 + 2i
    + i^2 = 2i\\) is pure, although neither factor is. The argument needs much less: \\(QR\\) is one quaternion, and one
    quaternion times a vector is in general not a vector, as \\(Q\\,v\\) above shows.`,
  },
  {
    id: 'triple',
    where: '§3',
    title: 'the triple product',
    cards: ['triple'],
    note: `
    Two lines of the paper's §3 computation (where \\(\\vec p\\) is our \\(v\\))
    have sign slips. It rewrites the scalar triple product \\((\\vec p\\times\\vec q)\\cdot\\vec r\\) (the paper calls it a
    vector triple product) as \\((\\vec p\\times\\vec r)\\cdot\\vec q\\); swapping two vectors in a triple product changes
    its sign, so it is \\(-(\\vec p\\times\\vec r)\\cdot\\vec q\\). Then it groups
    \\(-q_0(\\vec q\\cdot\\vec p) - q_0(\\vec p\\cdot\\vec r)\\) as \\(-q_0(\\vec q - \\vec r)\\cdot\\vec p\\), where
    \\(-q_0(\\vec q + \\vec r)\\cdot\\vec p\\) is meant: it is this form that vanishes for \\(\\vec r = -\\vec q\\). The
    two slips do not cancel: read as printed, the last line \\(-q_0(\\vec q - \\vec r)\\cdot\\vec p + (\\vec p\\times\\vec
    r)\\cdot\\vec q\\) vanishes for \\(\\vec r = \\vec q\\) and equals \\(-2q_0(\\vec q\\cdot\\vec p)\\) for
    \\(\\vec r = -\\vec q\\). The conclusion, \\(R = Q^{*}\\), is right all the same, as the lines above show.`,
  },
  {
    id: 'example',
    where: '§4',
    title: 'the worked example',
    cards: ['example'],
    note: `
    In the last lines of the paper's worked example, the cross product is
    taken with \\(+\\tfrac{\\sqrt2}{2}\\,i\\) where the factor \\(Q^{*}\\) brings \\(-\\tfrac{\\sqrt2}{2}\\,i\\), and it and the
    term before it are each printed \\(\\sqrt2\\) times too large (\\(\\tfrac{\\sqrt2}{2}\\) where \\(\\tfrac12\\) is meant):
    read literally, \\(j\\tfrac{\\sqrt2}{2} + \\tfrac{\\sqrt2}{2}k - j\\tfrac{\\sqrt2}{2} + \\tfrac{\\sqrt2}{2}k\\) would be
    \\(\\sqrt2\\,k\\). The correct line is \\(\\tfrac12 j + \\tfrac12 k - \\tfrac12 j + \\tfrac12 k = k\\), and the result \\(k\\)
    is right.`,
  },
  {
    id: 'eq10',
    where: '§5, eq. 10',
    title: 'repeated lines and a wrong term',
    cards: [],
    note: `
    In print, eq. 10's chain repeats some lines, and its last two lines
    put a second \\(-(\\vec q\\times\\vec v)\\times\\vec q\\) where \\(-2q_0(\\vec v\\times\\vec q)\\) belongs; the form above is
    the right one, and eq. 11 as printed is correct.`,
  },
  {
    id: 'matrices',
    where: '§5',
    title: 'the three matrices and the final one',
    cards: ['term1', 'term2', 'term3', 'final'],
    note: `
    The paper prints the first matrix with a stray \\(2q_0^2 - 1\\) in row 1,
    column 3 (a multiple of \\(v\\) is a multiple of the identity), the second with \\(2q_3\\) in row 3, column 3 where
    \\(2q_3^2\\) is meant, and labels the third \\(2q_0^2(\\vec v\\times\\vec q)\\) although its (correct) entries are those
    of \\(2q_0(\\vec q\\times\\vec v)\\). In the final matrix, row 1, column 3 is printed \\(2q_0^2 - 1\\); it is
    \\(2q_1q_3 + 2q_0q_2\\). The other entries are right. The last demo of this section checks each of these on your
    numbers.`,
  },
  {
    id: 'table3',
    where: '§6',
    title: '“Table 1” for Table 3',
    cards: ['table3'],
    note: `
    The paper's text says to use “the Simulation Algorithm of Table 1”. The
    algorithm is its Table 3; Table 1 is Hamilton's multiplication of triplets (§2).`,
  },
  {
    id: 'incomplete-turn',
    where: '§6',
    title: 'the incomplete turn',
    cards: [],
    note: `
    The paper's observations in §6 (“for rotation about the y-axis (0,1,0)
    it doesn't complete the cycle”, and about \\(x\\) “a particle is moving on straight line”), and the abstract's
    conclusion that the particle “is not able to reach its initial position” and shows “an incomplete rotation
    effect”, are effects of looking along the \\(z\\) axis without depth cues, not of the quaternion operator. A point
    \\((\\cos t, \\sin t, 0)\\) turned about \\(x\\) keeps its \\(x\\) and moves on a circle in a plane \\(x = \\cos t\\), which
    the front view flattens into a vertical segment. Every one of these rotations is complete.`,
  },
  {
    id: 'colour',
    where: '§6, Table 4',
    title: 'the colour experiment',
    cards: [],
    note: `
    The paper explains the colour experiment only by saying that OpenCV
    “treated RGB as BGR space”. The two orderings have opposite handedness: in BGR order a counter-clockwise
    \\(90^\\circ\\) turn about green sends blue \\((1, 0, 0)_{bgr}\\) to \\((0, 0, -1)_{bgr}\\), minus red, which clips to
    black; the clockwise, transposed matrix of Table 4 sends it to plus red, as Fig. 4 shows. In RGB order the
    counter-clockwise turn \\(Q\\,v\\,Q^{*}\\) sends blue \\((0, 0, 1)\\) to red \\((1, 0, 0)\\).`,
  },
];
