<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>LetterItem</name>
    <message>
        <location filename="../app/editor/canvas/letter_item.cpp" line="98"/>
        <source>Letter %1 of the word: %2%3</source>
        <translation>Buchstabe %1 des Worts: %2%3</translation>
    </message>
</context>
<context>
    <name>LevelSetGrowth</name>
    <message>
        <location filename="../plugins/subdivide-levelset/level_set_seeding.cpp" line="97"/>
        <source>Letters %1 and %2 start inside the same forced-cluster area; it goes to letter %1, which has the most of its outline inside, and the others grow from outside it (a documented correction).</source>
        <translation>Die Buchstaben %1 und %2 beginnen im selben erzwungenen Cluster; er geht an Buchstabe %1, dessen Umriss am meisten darin liegt, und die anderen wachsen von außerhalb (eine dokumentierte Korrektur).</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/level_set_seeding.cpp" line="200"/>
        <source>The forced-cluster curves leave letter %1 no pixel to grow from.</source>
        <translation>Die Kurven der erzwungenen Cluster lassen Buchstabe %1 kein Pixel zum Wachsen.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/level_set_seeding.cpp" line="202"/>
        <source>Letter %1 has no free pixel under its outline; its cluster grows from the nearest free pixel to its seed instead (a documented correction).</source>
        <translation>Buchstabe %1 hat kein freies Pixel unter seinem Umriss; sein Cluster wächst stattdessen vom freien Pixel aus, das seinem Startpunkt am nächsten liegt (eine dokumentierte Korrektur).</translation>
    </message>
</context>
<context>
    <name>MoveLetterTool</name>
    <message>
        <location filename="../app/editor/tools/move_letter_tool.cpp" line="49"/>
        <source>Drag to scale the letter</source>
        <translation>Ziehen, um den Buchstaben zu skalieren</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/move_letter_tool.cpp" line="50"/>
        <source>Drag to turn the letter (Shift: 15° steps)</source>
        <translation>Ziehen, um den Buchstaben zu drehen (Umschalt: in 15°-Schritten)</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/move_letter_tool.cpp" line="186"/>
        <source>scale %1</source>
        <translation>Skalierung %1</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/move_letter_tool.cpp" line="187"/>
        <source>turn %1°</source>
        <translation>Drehung %1°</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/move_letter_tool.cpp" line="200"/>
        <source>x %1  y %2</source>
        <translation>x %1  y %2</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/move_letter_tool.cpp" line="206"/>
        <source>  · lined up with ‘%1’</source>
        <translation>  · ausgerichtet an „%1“</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/move_letter_tool.cpp" line="209"/>
        <source>  · on the container&apos;s edge</source>
        <translation>  · am Rand des Containers</translation>
    </message>
</context>
<context>
    <name>PluginMetadata</name>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="8"/>
        <source>Tesseract legibility judge</source>
        <extracomment>judge-tesseract name</extracomment>
        <translation>Tesseract-Lesbarkeitsprüfung</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="10"/>
        <source>Reads each warped glyph as a single character with the Tesseract OCR engine (page segmentation mode 10, single character) and says whether it reads as its letter. Characters of a script the language data does not cover are judged unknown, not wrong.</source>
        <extracomment>judge-tesseract description</extracomment>
        <translation>Liest jede verzerrte Glyphe mit der Texterkennung Tesseract als einzelnes Zeichen (Seitenaufteilung 10, ein Zeichen) und sagt, ob sie als ihr Buchstabe gelesen wird. Zeichen einer Schrift, für die keine Sprachdaten installiert sind, gelten als unbekannt, nicht als falsch.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="12"/>
        <source>Language data</source>
        <extracomment>judge-tesseract language label</extracomment>
        <translation>Sprachdaten</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="14"/>
        <source>Tesseract language data to read with, e.g. eng, deu or eng+fra (the traineddata files installed under /usr/share/tesseract-ocr/5/tessdata).</source>
        <extracomment>judge-tesseract language description</extracomment>
        <translation>Tesseract-Sprachdaten, mit denen gelesen wird, z. B. eng, deu oder eng+fra (die traineddata-Dateien unter /usr/share/tesseract-ocr/5/tessdata).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="16"/>
        <source>Re-rank candidates</source>
        <extracomment>judge-tesseract rerank label</extracomment>
        <translation>Kandidaten neu ordnen</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="18"/>
        <source>During Warp &amp; Match, how many of each letter&apos;s cheapest whole candidates are read; the cheapest one that reads as its letter is drawn. 0 only judges the result (the editor&apos;s badges, the report).</source>
        <extracomment>judge-tesseract rerank description</extracomment>
        <translation>Wie viele der günstigsten unversehrten Kandidaten jedes Buchstabens beim Verzerren und Zuordnen gelesen werden; gezeichnet wird der günstigste, der als sein Buchstabe gelesen wird. 0 prüft nur das Ergebnis (die Markierungen im Editor, den Bericht).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="20"/>
        <source>Shape-context matching</source>
        <extracomment>match-shapecontext name</extracomment>
        <translation>Shape-Context-Zuordnung</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="22"/>
        <source>Scores a warped glyph against the original (Xu &amp; Kaplan 2007, §3.4): Δ = αΔg + βΔo + γΔa, where Δg is the mean χ² distance between the log-polar shape contexts (Belongie et al. 2002) of corresponding points, Δo = |θ|/π for the rotation θ of the least-squares rigid fit, and Δa = 1 − A_w/A_r.</source>
        <extracomment>match-shapecontext description</extracomment>
        <translation>Bewertet eine verzerrte Glyphe gegenüber dem Original (Xu &amp; Kaplan 2007, §3.4): Δ = αΔg + βΔo + γΔa, wobei Δg die mittlere χ²-Distanz zwischen den log-polaren Shape Contexts (Belongie et al. 2002) einander entsprechender Punkte ist, Δo = |θ|/π für die Drehung θ der starren Anpassung nach der Methode der kleinsten Quadrate und Δa = 1 − A_w/A_r.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="24"/>
        <source>Shape weight α</source>
        <extracomment>match-shapecontext alpha label</extracomment>
        <translation>Gewicht der Form α</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="26"/>
        <source>Weight of Δg, the shape-context distance between the warped glyph and the original.</source>
        <extracomment>match-shapecontext alpha description</extracomment>
        <translation>Gewicht von Δg, der Shape-Context-Distanz zwischen der verzerrten Glyphe und dem Original.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="28"/>
        <source>Orientation weight β</source>
        <extracomment>match-shapecontext beta label</extracomment>
        <translation>Gewicht der Ausrichtung β</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="30"/>
        <source>Weight of Δo = |θ|/π, the rotation the warp gives the glyph (1 for a half-turn).</source>
        <extracomment>match-shapecontext beta description</extracomment>
        <translation>Gewicht von Δo = |θ|/π, der Drehung, die die Verzerrung der Glyphe gibt (1 bei einer halben Drehung).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="32"/>
        <source>Area weight γ</source>
        <extracomment>match-shapecontext gamma label</extracomment>
        <translation>Gewicht der Fläche γ</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="34"/>
        <source>Weight of Δa = 1 − A_w/A_r, the part of the subregion the warped glyph leaves empty.</source>
        <extracomment>match-shapecontext gamma description</extracomment>
        <translation>Gewicht von Δa = 1 − A_w/A_r, dem Teil des Teilbereichs, den die verzerrte Glyphe leer lässt.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="36"/>
        <source>Radial bins</source>
        <extracomment>match-shapecontext radialBins label</extracomment>
        <translation>Radiale Klassen</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="38"/>
        <source>Log-distance bins of each shape context.</source>
        <extracomment>match-shapecontext radialBins description</extracomment>
        <translation>Klassen des logarithmischen Abstands in jedem Shape Context.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="40"/>
        <source>Angular bins</source>
        <extracomment>match-shapecontext angularBins label</extracomment>
        <translation>Winkelklassen</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="42"/>
        <source>Direction bins of each shape context; bin 0 is centred on the +x axis.</source>
        <extracomment>match-shapecontext angularBins description</extracomment>
        <translation>Richtungsklassen jedes Shape Context; Klasse 0 ist auf der +x-Achse zentriert.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="44"/>
        <source>Inner radius</source>
        <extracomment>match-shapecontext innerRadius label</extracomment>
        <translation>Innenradius</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="46"/>
        <source>First radial bin edge, in units of the shape&apos;s mean pairwise distance; nearer points share the innermost bin.</source>
        <extracomment>match-shapecontext innerRadius description</extracomment>
        <translation>Erste Grenze der radialen Klassen, in Einheiten des mittleren paarweisen Abstands der Form; nähere Punkte teilen sich die innerste Klasse.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="48"/>
        <source>Outer radius</source>
        <extracomment>match-shapecontext outerRadius label</extracomment>
        <translation>Außenradius</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="50"/>
        <source>Last radial bin edge, in units of the mean pairwise distance; points at or beyond it are not counted. Must exceed the inner radius.</source>
        <extracomment>match-shapecontext outerRadius description</extracomment>
        <translation>Letzte Grenze der radialen Klassen, in Einheiten des mittleren paarweisen Abstands; Punkte auf oder jenseits dieser Grenze werden nicht gezählt. Muss größer als der Innenradius sein.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="52"/>
        <source>Rotation-invariant shape term</source>
        <extracomment>match-shapecontext rotationInvariant label</extracomment>
        <translation>Drehinvarianter Formterm</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="54"/>
        <source>Compare the shape contexts after undoing the fitted rotation, so that only Δo penalises turning. Off, as in Belongie et al., a rotated glyph also costs shape.</source>
        <extracomment>match-shapecontext rotationInvariant description</extracomment>
        <translation>Die Shape Contexts vergleichen, nachdem die angepasste Drehung rückgängig gemacht wurde, sodass nur Δo das Drehen bestraft. Aus (wie bei Belongie et al.) erhöht eine gedrehte Glyphe auch die Formkosten.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="56"/>
        <source>GrabCut</source>
        <extracomment>segment-grabcut name</extracomment>
        <translation>GrabCut</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="58"/>
        <source>OpenCV GrabCut (Rother, Kolmogorov &amp; Blake, SIGGRAPH 2004) seeded from the strokes: strokes are definite, the rest starts as probable object or background by colour-geodesic distance to the strokes; large photos are iterated at a working size and refined at full resolution.</source>
        <extracomment>segment-grabcut description</extracomment>
        <translation>OpenCV GrabCut (Rother, Kolmogorov &amp; Blake, SIGGRAPH 2004) ausgehend von den Pinselstrichen: Die Pinselstriche gelten als sicher, der Rest beginnt je nach farbgeodätischer Distanz zu den Pinselstrichen als wahrscheinliches Objekt oder wahrscheinlicher Hintergrund; große Fotos werden in einer Arbeitsgröße iteriert und in voller Auflösung verfeinert.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="60"/>
        <source>Iterations</source>
        <extracomment>segment-grabcut iterations label</extracomment>
        <translation>Iterationen</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="62"/>
        <source>GrabCut iterations (colour models re-estimated, then a graph cut) at the working size.</source>
        <extracomment>segment-grabcut iterations description</extracomment>
        <translation>GrabCut-Iterationen (Farbmodelle neu geschätzt, dann ein Graph-Cut) in der Arbeitsgröße.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="64"/>
        <source>Working size (pixels)</source>
        <extracomment>segment-grabcut workingPixels label</extracomment>
        <translation>Arbeitsgröße (Pixel)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="66"/>
        <source>Photos larger than this are scaled down for the GrabCut iterations, then refined at full resolution by a pixel graph cut along the boundary.</source>
        <extracomment>segment-grabcut workingPixels description</extracomment>
        <translation>Fotos mit mehr Pixeln werden für die GrabCut-Iterationen verkleinert und dann in voller Auflösung durch einen Pixel-Graph-Cut entlang der Grenze verfeinert.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="68"/>
        <source>Geodesic start</source>
        <extracomment>segment-grabcut geodesicInit label</extracomment>
        <translation>Geodätischer Start</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="70"/>
        <source>Start unmarked pixels nearer (colour-geodesically) to a foreground stroke as probable object; off starts them all as probable background (plain GrabCut).</source>
        <extracomment>segment-grabcut geodesicInit description</extracomment>
        <translation>Nicht markierte Pixel, die (farbgeodätisch) näher an einem Pinselstrich auf dem Objekt liegen, als wahrscheinliches Objekt beginnen lassen; aus: Alle beginnen als wahrscheinlicher Hintergrund (einfaches GrabCut).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="72"/>
        <source>Only stroked parts</source>
        <extracomment>segment-grabcut keepStroked label</extracomment>
        <translation>Nur bemalte Teile</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="74"/>
        <source>Keep only the parts of the object that touch a foreground stroke, and fill small unmarked holes.</source>
        <extracomment>segment-grabcut keepStroked description</extracomment>
        <translation>Nur die Teile des Objekts behalten, die einen Pinselstrich auf dem Objekt berühren, und kleine nicht markierte Löcher füllen.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="76"/>
        <source>Lazy Snapping</source>
        <extracomment>segment-lazysnapping name</extracomment>
        <translation>Lazy Snapping</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="78"/>
        <source>Lazy Snapping (Li, Sun, Tang &amp; Shum, SIGGRAPH 2004), as in the paper&apos;s §3.1: watershed regions, K-means colour likelihoods from the strokes, a region graph cut (Boost.Graph Boykov–Kolmogorov) with the strokes as hard constraints, then a pixel graph cut in a band along the boundary.</source>
        <extracomment>segment-lazysnapping description</extracomment>
        <translation>Lazy Snapping (Li, Sun, Tang &amp; Shum, SIGGRAPH 2004), wie in §3.1 des Artikels: Wasserscheiden-Regionen, K-Means-Farbwahrscheinlichkeiten aus den Pinselstrichen, ein Graph-Cut über die Regionen (Boost.Graph Boykov–Kolmogorov) mit den Pinselstrichen als harten Bedingungen, dann ein Pixel-Graph-Cut in einem Band entlang der Grenze.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="80"/>
        <source>Region size (px)</source>
        <extracomment>segment-lazysnapping regionSize label</extracomment>
        <translation>Regionsgröße (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="82"/>
        <source>Spacing of the watershed markers at the working size: the over-segmentation&apos;s region size.</source>
        <extracomment>segment-lazysnapping regionSize description</extracomment>
        <translation>Abstand der Wasserscheiden-Marker in der Arbeitsgröße: die Regionsgröße der Übersegmentierung.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="84"/>
        <source>Colour clusters</source>
        <extracomment>segment-lazysnapping clusters label</extracomment>
        <translation>Farbcluster</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="86"/>
        <source>K-means clusters for each of the foreground and background stroke colours (64 in Lazy Snapping).</source>
        <extracomment>segment-lazysnapping clusters description</extracomment>
        <translation>K-Means-Cluster jeweils für die Farben der Pinselstriche auf dem Objekt und auf dem Hintergrund (64 bei Lazy Snapping).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="88"/>
        <source>Smoothness</source>
        <extracomment>segment-lazysnapping lambda label</extracomment>
        <translation>Glattheit</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="90"/>
        <source>Weight of the boundary term against the colour term in the region graph cut.</source>
        <extracomment>segment-lazysnapping lambda description</extracomment>
        <translation>Gewicht des Grenzterms gegenüber dem Farbterm im Graph-Cut über die Regionen.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="92"/>
        <source>Refinement band (px)</source>
        <extracomment>segment-lazysnapping bandRadius label</extracomment>
        <translation>Verfeinerungsband (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="94"/>
        <source>Half width, at the working size, of the band along the boundary relabelled per pixel (0 = no refinement).</source>
        <extracomment>segment-lazysnapping bandRadius description</extracomment>
        <translation>Halbe Breite (in der Arbeitsgröße) des Bands entlang der Grenze, das pixelweise neu klassifiziert wird (0 = keine Verfeinerung).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="96"/>
        <source>Band smoothness</source>
        <extracomment>segment-lazysnapping bandLambda label</extracomment>
        <translation>Glattheit im Band</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="98"/>
        <source>Weight of the boundary term in the pixel graph cut of the band.</source>
        <extracomment>segment-lazysnapping bandLambda description</extracomment>
        <translation>Gewicht des Grenzterms im Pixel-Graph-Cut des Bands.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="100"/>
        <source>Geodesic prior</source>
        <extracomment>segment-lazysnapping geodesicPrior label</extracomment>
        <translation>Geodätischer Anteil</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="102"/>
        <source>Mixes into the colour term how much nearer (colour-geodesically) a region is to the foreground strokes than to the background ones; 0 is Lazy Snapping&apos;s colour term alone.</source>
        <extracomment>segment-lazysnapping geodesicPrior description</extracomment>
        <translation>Mischt in den Farbterm, um wie viel (farbgeodätisch) näher eine Region an den Pinselstrichen auf dem Objekt liegt als an denen auf dem Hintergrund; 0 ist der Farbterm von Lazy Snapping allein.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="104"/>
        <source>Photos larger than this are segmented scaled down, then refined at full resolution along the boundary.</source>
        <extracomment>segment-lazysnapping workingPixels description</extracomment>
        <translation>Fotos mit mehr Pixeln werden verkleinert segmentiert und dann in voller Auflösung entlang der Grenze verfeinert.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="106"/>
        <source>Spread the colour models</source>
        <extracomment>segment-lazysnapping modelSpread label</extracomment>
        <translation>Farbmodelle ausweiten</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="108"/>
        <source>Cluster the colours of all pixels colour-geodesically nearer to each side&apos;s strokes, not only the stroke pixels (few strokes rarely show all of the object&apos;s colours).</source>
        <extracomment>segment-lazysnapping modelSpread description</extracomment>
        <translation>Die Farben aller Pixel clustern, die farbgeodätisch näher an den Pinselstrichen der jeweiligen Seite liegen, nicht nur die Pixel der Pinselstriche (wenige Pinselstriche zeigen selten alle Farben des Objekts).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="110"/>
        <source>Region graph cuts; each after the first re-clusters the colours of the last cut&apos;s two sides, as GrabCut does.</source>
        <extracomment>segment-lazysnapping iterations description</extracomment>
        <translation>Graph-Cuts über die Regionen; jeder nach dem ersten clustert die Farben der beiden Seiten des vorigen Cuts neu, wie es GrabCut tut.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="152"/>
        <source>Rough outline</source>
        <extracomment>style-rough name</extracomment>
        <translation>Rauer Umriss</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="154"/>
        <source>Perturbs each glyph&apos;s boundary along its normal with smooth noise along the arc length, then fills it (holes kept); ink stays inside the glyph&apos;s subregion.</source>
        <extracomment>style-rough description</extracomment>
        <translation>Verschiebt den Umriss jeder Glyphe entlang seiner Normalen mit glattem Rauschen entlang der Bogenlänge und füllt ihn dann (Löcher bleiben erhalten); die Tinte bleibt im Teilbereich der Glyphe.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="116"/>
        <source>Colour</source>
        <extracomment>style-engraving color label</extracomment>
        <translation>Farbe</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="118"/>
        <source>Ink colour, #rrggbb or #rrggbbaa.</source>
        <extracomment>style-engraving color description</extracomment>
        <translation>Farbe der Tinte, #rrggbb oder #rrggbbaa.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="156"/>
        <source>Amplitude (px)</source>
        <extracomment>style-rough amplitude label</extracomment>
        <translation>Amplitude (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="158"/>
        <source>Largest displacement of the boundary along its normal; 0 draws the glyph unchanged.</source>
        <extracomment>style-rough amplitude description</extracomment>
        <translation>Größte Verschiebung des Umrisses entlang seiner Normalen; 0 zeichnet die Glyphe unverändert.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="160"/>
        <source>Wavelength (px)</source>
        <extracomment>style-rough wavelength label</extracomment>
        <translation>Wellenlänge (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="162"/>
        <source>Arc length between the noise&apos;s lattice points: small values give a ragged edge, large ones a gentle wobble.</source>
        <extracomment>style-rough wavelength description</extracomment>
        <translation>Bogenlänge zwischen den Gitterpunkten des Rauschens: Kleine Werte ergeben eine ausgefranste Kante, große eine sanfte Welligkeit.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="164"/>
        <source>Octaves</source>
        <extracomment>style-rough octaves label</extracomment>
        <translation>Oktaven</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="166"/>
        <source>Layers of noise, each at half the wavelength and half the amplitude of the one before.</source>
        <extracomment>style-rough octaves description</extracomment>
        <translation>Schichten von Rauschen, jede mit der halben Wellenlänge und der halben Amplitude der vorigen.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="148"/>
        <source>Seed</source>
        <extracomment>style-engraving seed label</extracomment>
        <translation>Startwert</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="112"/>
        <source>Engraving</source>
        <extracomment>style-engraving name</extracomment>
        <translation>Gravur</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="114"/>
        <source>Fills each glyph with hatch lines, cross-hatching or stipple dots, as an engraver or a pen drawing would, with an optional outline band so the letter keeps its edge; ink stays inside the glyph and its subregion.</source>
        <extracomment>style-engraving description</extracomment>
        <translation>Füllt jede Glyphe mit Schraffurlinien, Kreuzschraffur oder Punkten, wie ein Graveur oder eine Federzeichnung, wahlweise mit einem Randband, damit der Buchstabe seine Kante behält; die Tinte bleibt in der Glyphe und ihrer Teilregion.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="120"/>
        <source>Pattern</source>
        <extracomment>style-engraving pattern label</extracomment>
        <translation>Muster</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="122"/>
        <source>Parallel lines, two crossing sets of lines, or dots.</source>
        <extracomment>style-engraving pattern description</extracomment>
        <translation>Parallele Linien, zwei sich kreuzende Liniensätze oder Punkte.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="124"/>
        <source>Spacing (px)</source>
        <extracomment>style-engraving spacing label</extracomment>
        <translation>Abstand (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="126"/>
        <source>Distance between hatch lines, or the least distance between dots&apos; centres.</source>
        <extracomment>style-engraving spacing description</extracomment>
        <translation>Abstand zwischen den Schraffurlinien oder der kleinste Abstand zwischen den Mittelpunkten der Punkte.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="128"/>
        <source>Angle (°)</source>
        <extracomment>style-engraving angle label</extracomment>
        <translation>Winkel (°)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="130"/>
        <source>Direction of the hatch lines, counter-clockwise from horizontal; cross-hatching adds the lines at right angles.</source>
        <extracomment>style-engraving angle description</extracomment>
        <translation>Richtung der Schraffurlinien, gegen den Uhrzeigersinn von der Waagerechten; die Kreuzschraffur fügt die Linien im rechten Winkel hinzu.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="132"/>
        <source>Width (px)</source>
        <extracomment>style-engraving width label</extracomment>
        <translation>Breite (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="134"/>
        <source>Width of the hatch lines and of the outline band, or the diameter of the dots.</source>
        <extracomment>style-engraving width description</extracomment>
        <translation>Breite der Schraffurlinien und des Randbands oder der Durchmesser der Punkte.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="136"/>
        <source>Jitter</source>
        <extracomment>style-engraving jitter label</extracomment>
        <translation>Streuung</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="138"/>
        <source>How much each glyph varies, as by hand: the hatching&apos;s angle (up to ±7.5° at 1) and the dots&apos; sizes (up to ±50 %); 0 draws every glyph alike.</source>
        <extracomment>style-engraving jitter description</extracomment>
        <translation>Wie stark jede Glyphe wie von Hand abweicht: der Winkel der Schraffur (bis ±7,5° bei 1) und die Größe der Punkte (bis ±50 %); 0 zeichnet jede Glyphe gleich.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="140"/>
        <source>Wave</source>
        <extracomment>style-engraving wave label</extracomment>
        <translation>Welle</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="142"/>
        <source>Hatch lines as waves, as in an engraved banknote: 0 straight, 1 a wave two spacings high; the waves of neighbouring glyphs continue each other.</source>
        <extracomment>style-engraving wave description</extracomment>
        <translation>Schraffurlinien als Wellen, wie auf einer gestochenen Banknote: 0 gerade, 1 eine Welle von zwei Abständen Höhe; die Wellen benachbarter Glyphen setzen einander fort.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="144"/>
        <source>Outline</source>
        <extracomment>style-engraving outline label</extracomment>
        <translation>Umriss</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="146"/>
        <source>Also draw a band one width wide along the inside of the glyph&apos;s edge, so thin hatching still reads as the letter.</source>
        <extracomment>style-engraving outline description</extracomment>
        <translation>Zeichnet zusätzlich ein Band von einer Breite entlang der Innenseite der Glyphenkante, damit auch feine Schraffur als Buchstabe lesbar bleibt.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="150"/>
        <source>Random seed, combined with the glyph&apos;s own seed; the same seed draws the same marks.</source>
        <extracomment>style-engraving seed description</extracomment>
        <translation>Zufallsstartwert, kombiniert mit dem eigenen Startwert der Glyphe; derselbe Startwert zeichnet dieselben Striche.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="168"/>
        <source>Random seed, combined with the glyph&apos;s own seed; the same seed draws the same outline.</source>
        <extracomment>style-rough seed description</extracomment>
        <translation>Zufallsstartwert, kombiniert mit dem eigenen Startwert der Glyphe; derselbe Startwert zeichnet denselben Umriss.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="170"/>
        <source>Solid fill</source>
        <extracomment>style-solid name</extracomment>
        <translation>Einfarbige Füllung</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="172"/>
        <source>Fills each warped glyph with one flat colour; holes (counters) stay empty.</source>
        <extracomment>style-solid description</extracomment>
        <translation>Füllt jede verzerrte Glyphe mit einer einzigen flachen Farbe; Löcher (Punzen) bleiben leer.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="174"/>
        <source>Opacity</source>
        <extracomment>style-solid opacity label</extracomment>
        <translation>Deckkraft</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="176"/>
        <source>Multiplies the colour&apos;s alpha: 0 is invisible, 1 is the colour as given.</source>
        <extracomment>style-solid opacity description</extracomment>
        <translation>Multipliziert den Alphawert der Farbe: 0 ist unsichtbar, 1 ist die Farbe wie angegeben.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="178"/>
        <source>Streamlines</source>
        <extracomment>style-streamlines name</extracomment>
        <translation>Stromlinien</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="180"/>
        <source>Fills each glyph with long curved strokes following a direction field interpolated (radial basis functions, doubled angle) from the glyph&apos;s guide curves, or along its principal axis without them; evenly spaced after Jobard and Lefer, tapered at the ends, clipped to the glyph.</source>
        <extracomment>style-streamlines description</extracomment>
        <translation>Füllt jede Glyphe mit langen, gebogenen Strichen, die einem Richtungsfeld folgen, das aus den Führungskurven der Glyphe interpoliert wird (radiale Basisfunktionen, verdoppelter Winkel), ohne Führungskurven entlang ihrer Hauptachse; gleichmäßig verteilt nach Jobard und Lefer, an den Enden verjüngt, auf die Glyphe beschnitten.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="182"/>
        <source>Stroke colour, #rrggbb or #rrggbbaa.</source>
        <extracomment>style-streamlines color description</extracomment>
        <translation>Farbe der Striche, #rrggbb oder #rrggbbaa.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="184"/>
        <source>Stroke width (px)</source>
        <extracomment>style-streamlines width label</extracomment>
        <translation>Strichbreite (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="186"/>
        <source>Width of each streamline away from its tapered ends.</source>
        <extracomment>style-streamlines width description</extracomment>
        <translation>Breite jeder Stromlinie abseits ihrer verjüngten Enden.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="188"/>
        <source>Separation (px)</source>
        <extracomment>style-streamlines d_sep label</extracomment>
        <translation>Abstand (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="190"/>
        <source>Jobard–Lefer d_sep: the distance between neighbouring streamlines.</source>
        <extracomment>style-streamlines d_sep description</extracomment>
        <translation>Jobard–Lefer d_sep: der Abstand zwischen benachbarten Stromlinien.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="192"/>
        <source>Stop distance (× separation)</source>
        <extracomment>style-streamlines d_test label</extracomment>
        <translation>Stoppabstand (× Abstand)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="194"/>
        <source>Jobard–Lefer d_test as a fraction of d_sep: a line stops when it comes this close to another.</source>
        <extracomment>style-streamlines d_test description</extracomment>
        <translation>Jobard–Lefer d_test als Bruchteil von d_sep: Eine Linie endet, wenn sie einer anderen so nahe kommt.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="196"/>
        <source>Integration step (px)</source>
        <extracomment>style-streamlines step label</extracomment>
        <translation>Integrationsschritt (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="198"/>
        <source>Step of the Runge–Kutta integration; capped at half of d_test.</source>
        <extracomment>style-streamlines step description</extracomment>
        <translation>Schrittweite der Runge–Kutta-Integration; höchstens die Hälfte von d_test.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="200"/>
        <source>Integrator</source>
        <extracomment>style-streamlines integrator label</extracomment>
        <translation>Integrator</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="202"/>
        <source>Runge–Kutta order: rk2 (midpoint) or rk4.</source>
        <extracomment>style-streamlines integrator description</extracomment>
        <translation>Ordnung des Runge–Kutta-Verfahrens: rk2 (Mittelpunktregel) oder rk4.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="204"/>
        <source>End taper (px)</source>
        <extracomment>style-streamlines taper label</extracomment>
        <translation>Endverjüngung (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="206"/>
        <source>Length over which each end narrows to a point; 0 for blunt ends.</source>
        <extracomment>style-streamlines taper description</extracomment>
        <translation>Länge, über die sich jedes Ende zu einer Spitze verjüngt; 0 für stumpfe Enden.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="208"/>
        <source>Shortest line (px)</source>
        <extracomment>style-streamlines min_length label</extracomment>
        <translation>Kürzeste Linie (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="210"/>
        <source>Streamlines shorter than this are dropped.</source>
        <extracomment>style-streamlines min_length description</extracomment>
        <translation>Kürzere Stromlinien werden verworfen.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="212"/>
        <source>RBF kernel</source>
        <extracomment>style-streamlines kernel label</extracomment>
        <translation>RBF-Kern</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="214"/>
        <source>Radial basis function interpolating the guide curves&apos; directions.</source>
        <extracomment>style-streamlines kernel description</extracomment>
        <translation>Radiale Basisfunktion, die die Richtungen der Führungskurven interpoliert.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="216"/>
        <source>Kernel scale (px)</source>
        <extracomment>style-streamlines kernel_scale label</extracomment>
        <translation>Kerngröße (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="218"/>
        <source>Width of the Gaussian, offset of the multiquadric; unused by thin-plate.</source>
        <extracomment>style-streamlines kernel_scale description</extracomment>
        <translation>Breite der Gauß-Funktion (gaussian), Versatz der Multiquadrik (multiquadric); bei thin-plate ohne Wirkung.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="220"/>
        <source>Level-set subdivision</source>
        <extracomment>subdivide-levelset name</extracomment>
        <translation>Level-Set-Unterteilung</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="222"/>
        <source>Grows one cluster per letter from its rasterised outline at a constant rate until the container is consumed, relaxes the letters to their clusters&apos; centroids (Lloyd), and traces each cluster into an editable Bézier path with potrace (Xu &amp; Kaplan 2007, §3.2). Places letters in reading order when none are given.</source>
        <extracomment>subdivide-levelset description</extracomment>
        <translation>Lässt von jedem Buchstaben aus, ausgehend von seinem gerasterten Umriss, mit konstanter Geschwindigkeit einen Cluster wachsen, bis der Container aufgebraucht ist, relaxiert die Buchstaben zu den Schwerpunkten ihrer Cluster (Lloyd) und zeichnet jeden Cluster mit potrace als bearbeitbaren Bézierpfad nach (Xu &amp; Kaplan 2007, §3.2). Verteilt die Buchstaben in Lesereihenfolge, wenn keine Positionen vorgegeben sind.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="224"/>
        <source>Relaxation steps</source>
        <extracomment>subdivide-levelset iterations label</extracomment>
        <translation>Relaxationsschritte</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="226"/>
        <source>Lloyd steps run at most by one Run; the editor&apos;s Step runs one.</source>
        <extracomment>subdivide-levelset iterations description</extracomment>
        <translation>Lloyd-Schritte, die „Ausführen“ höchstens durchläuft; „Schritt“ im Editor führt einen aus.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="228"/>
        <source>Settled below (px)</source>
        <extracomment>subdivide-levelset tolerance label</extracomment>
        <translation>Ruhe unter (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="230"/>
        <source>Relaxation stops when no letter moves more than this.</source>
        <extracomment>subdivide-levelset tolerance description</extracomment>
        <translation>Die Relaxation endet, wenn sich kein Buchstabe weiter als diesen Wert bewegt.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="232"/>
        <source>Snugness</source>
        <extracomment>subdivide-levelset snugness label</extracomment>
        <translation>Passgenauigkeit</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="234"/>
        <source>How much of its cluster a letter&apos;s outline may span when rescaled (1 = touching the cluster&apos;s edge).</source>
        <extracomment>subdivide-levelset snugness description</extracomment>
        <translation>Wie viel seines Clusters der Umriss eines Buchstabens beim Skalieren überspannen darf (1 = berührt den Rand des Clusters).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="236"/>
        <source>Auto-orient</source>
        <extracomment>subdivide-levelset autoOrient label</extracomment>
        <translation>Automatisch ausrichten</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="238"/>
        <source>Turn each letter to its cluster&apos;s principal axis; off keeps the designer&apos;s angles.</source>
        <extracomment>subdivide-levelset autoOrient description</extracomment>
        <translation>Jeden Buchstaben zur Hauptachse seines Clusters drehen; aus: Die von Hand gesetzten Winkel bleiben erhalten.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="240"/>
        <source>Keep the most even</source>
        <extracomment>subdivide-levelset keepBest label</extracomment>
        <translation>Gleichmäßigste behalten</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="242"/>
        <source>A run of several steps returns the most even subdivision it met (area spread plus consecutive letters apart), not the last; a single step is always taken.</source>
        <extracomment>subdivide-levelset keepBest description</extracomment>
        <translation>Ein Lauf über mehrere Schritte liefert die gleichmäßigste Unterteilung, die er erreicht hat (Streuung der Flächen plus getrennt liegende aufeinanderfolgende Buchstaben), nicht die letzte; ein einzelner Schritt wird immer übernommen.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="244"/>
        <source>Keep the reading order</source>
        <extracomment>subdivide-levelset keepOrder label</extracomment>
        <translation>Lesereihenfolge beibehalten</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="246"/>
        <source>When the seeds read in order (a designer&apos;s or the automatic placement&apos;s), relaxation moves a letter less, or not at all, where its move would change its place in the reading order; off, every letter goes to its cluster&apos;s centroid.</source>
        <extracomment>subdivide-levelset keepOrder description</extracomment>
        <translation>Wenn die Startpunkte in Lesereihenfolge stehen (von Hand oder von der automatischen Platzierung gesetzt), bewegt die Relaxation einen Buchstaben weniger oder gar nicht, wo er sonst seinen Platz in der Lesereihenfolge verlöre; aus: jeder Buchstabe geht zum Schwerpunkt seines Clusters.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="248"/>
        <source>One type size</source>
        <extracomment>subdivide-levelset oneTypeSize label</extracomment>
        <translation>Eine Schriftgröße</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="250"/>
        <source>No letter grows beyond the word&apos;s median fitting size when relaxing, so big clusters do not breed bigger letters; off gives every letter its own snug fit, as in the paper.</source>
        <extracomment>subdivide-levelset oneTypeSize description</extracomment>
        <translation>Beim Relaxieren wächst kein Buchstabe über den Median der Passgrößen des Worts hinaus, sodass große Cluster keine größeren Buchstaben hervorbringen; aus: Jeder Buchstabe bekommt seine eigene enge Passung, wie im Artikel.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="252"/>
        <source>Smoothing passes</source>
        <extracomment>subdivide-levelset smoothIterations label</extracomment>
        <translation>Glättungsdurchgänge</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="254"/>
        <source>Open and close passes that smooth each region&apos;s boundary.</source>
        <extracomment>subdivide-levelset smoothIterations description</extracomment>
        <translation>Durchgänge aus Öffnen und Schließen, die den Rand jedes Bereichs glätten.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="256"/>
        <source>Smoothing kernel (px)</source>
        <extracomment>subdivide-levelset smoothKernel label</extracomment>
        <translation>Glättungskern (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="258"/>
        <source>Diameter of the elliptical kernel of the smoothing passes.</source>
        <extracomment>subdivide-levelset smoothKernel description</extracomment>
        <translation>Durchmesser des elliptischen Kerns der Glättungsdurchgänge.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="260"/>
        <source>Gap kernel (px)</source>
        <extracomment>subdivide-levelset gapKernel label</extracomment>
        <translation>Lückenkern (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="262"/>
        <source>Diameter of the kernel of the three final opens that shrink the regions and make gaps between them.</source>
        <extracomment>subdivide-levelset gapKernel description</extracomment>
        <translation>Durchmesser des Kerns der drei abschließenden Öffnungen, die die Bereiche verkleinern und Lücken zwischen ihnen schaffen.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="264"/>
        <source>Curve fit tolerance</source>
        <extracomment>subdivide-levelset curveTolerance label</extracomment>
        <translation>Kurventoleranz</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="266"/>
        <source>potrace&apos;s optimisation tolerance: larger merges more curve segments.</source>
        <extracomment>subdivide-levelset curveTolerance description</extracomment>
        <translation>Optimierungstoleranz von potrace: Größere Werte fassen mehr Kurvensegmente zusammen.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="268"/>
        <source>Corner threshold</source>
        <extracomment>subdivide-levelset cornerThreshold label</extracomment>
        <translation>Eckenschwelle</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="270"/>
        <source>potrace&apos;s alphamax: smaller keeps more corners.</source>
        <extracomment>subdivide-levelset cornerThreshold description</extracomment>
        <translation>alphamax von potrace: Kleinere Werte behalten mehr Ecken.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="272"/>
        <source>Placement: Lloyd steps</source>
        <extracomment>subdivide-levelset placementIterations label</extracomment>
        <translation>Verteilen: Lloyd-Schritte</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="274"/>
        <source>Automatic placement: geodesic Lloyd steps at most for each starting layout of the letters (docs/placement.md).</source>
        <extracomment>subdivide-levelset placementIterations description</extracomment>
        <translation>Automatisches Verteilen: höchstens so viele geodätische Lloyd-Schritte für jede Startanordnung der Buchstaben (docs/placement.md).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="276"/>
        <source>Placement: grid size (px)</source>
        <extracomment>subdivide-levelset placementResolution label</extracomment>
        <translation>Verteilen: Rastergröße (px)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="278"/>
        <source>Automatic placement works on the container scaled so its longer side has about this many pixels (finer when there are many letters).</source>
        <extracomment>subdivide-levelset placementResolution description</extracomment>
        <translation>Das automatische Verteilen arbeitet auf dem Container, so skaliert, dass seine längere Seite etwa so viele Pixel hat (feiner bei vielen Buchstaben).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="280"/>
        <source>Placement: letter size</source>
        <extracomment>subdivide-levelset placementFill label</extracomment>
        <translation>Verteilen: Buchstabengröße</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="282"/>
        <source>Automatic placement: largest share of its region a letter&apos;s bounding box may cover; letters are also kept inside their regions and in one type size.</source>
        <extracomment>subdivide-levelset placementFill description</extracomment>
        <translation>Automatisches Verteilen: größter Anteil seines Bereichs, den das umschließende Rechteck eines Buchstabens bedecken darf; die Buchstaben bleiben außerdem in ihren Bereichen und in einer Schriftgröße.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="284"/>
        <source>Placement: thin parts</source>
        <extracomment>subdivide-levelset thinParts label</extracomment>
        <translation>Verteilen: dünne Teile</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="286"/>
        <source>Automatic placement leaves out parts of the shape narrower than this fraction of the letter height (legs, tails, antennae) as exclusion curves: they are drawn from the container instead of receiving a letter that would tear in them. 0 packs every part.</source>
        <extracomment>subdivide-levelset thinParts description</extracomment>
        <translation>Das automatische Verteilen lässt Teile der Form, die schmaler als dieser Bruchteil der Buchstabenhöhe sind (Beine, Schwänze, Fühler), als Ausschlusskurven aus: Sie werden aus dem Behälter gezeichnet, statt einen Buchstaben zu bekommen, der in ihnen zerrissen würde. 0 füllt jeden Teil.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="288"/>
        <source>Keep lines level</source>
        <extracomment>subdivide-levelset lineZones label</extracomment>
        <translation>Zeilen waagerecht halten</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="290"/>
        <source>When the letters are set in lines, each line&apos;s clusters grow within the band of rows between its neighbours first, so a line&apos;s glyphs share one height; the rest of the shape then goes to the nearest cluster.</source>
        <extracomment>subdivide-levelset lineZones description</extracomment>
        <translation>Sind die Buchstaben in Zeilen gesetzt, wachsen die Cluster jeder Zeile zuerst im Streifen zwischen ihren Nachbarzeilen, sodass die Glyphen einer Zeile eine Höhe teilen; der Rest der Form geht dann an den nächsten Cluster.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="292"/>
        <source>Placement: set as text</source>
        <extracomment>subdivide-levelset placementAsText label</extracomment>
        <translation>Platzierung: als Text setzen</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="294"/>
        <source>Automatic placement sets the text in lines inside the shape, as a typographer sets a shaped column: lines from the top, each read left to right (right to left for Hebrew and Arabic), broken at word boundaries where the shape allows. Off spreads the letters freely and finds a reading path through them (one word only).</source>
        <extracomment>subdivide-levelset placementAsText description</extracomment>
        <translation>Die automatische Platzierung setzt den Text in Zeilen in die Form, wie ein Setzer eine geformte Spalte setzt: Zeilen von oben, jede von links nach rechts gelesen (bei Hebräisch und Arabisch von rechts nach links), an Wortgrenzen umbrochen, wo die Form es erlaubt. Aus verteilt die Buchstaben frei und sucht einen Lesepfad durch sie (nur ein Wort).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="296"/>
        <source>Space between words</source>
        <extracomment>subdivide-levelset wordGap label</extracomment>
        <translation>Abstand zwischen Wörtern</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="298"/>
        <source>The gap left between two words on a line, as a fraction of the letter height: placement keeps it free and the subregions stop short of it.</source>
        <extracomment>subdivide-levelset wordGap description</extracomment>
        <translation>Der Abstand zwischen zwei Wörtern einer Zeile, als Anteil der Buchstabenhöhe: Die Platzierung hält ihn frei, und die Teilbereiche enden davor.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="300"/>
        <source>Working pixels per letter</source>
        <extracomment>subdivide-levelset workingPixels label</extracomment>
        <translation>Arbeitspixel je Buchstabe</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="302"/>
        <source>Growth and relaxation run on a copy of a large container scaled to about this many inside pixels per letter (counting at least 10 letters), then the clusters are put back at full resolution; 0 works at full resolution throughout.</source>
        <extracomment>subdivide-levelset workingPixels description</extracomment>
        <translation>Wachstum und Relaxation laufen auf einer Kopie eines großen Containers, skaliert auf etwa so viele Innenpixel je Buchstabe (mindestens 10 Buchstaben gezählt); danach werden die Cluster in voller Auflösung zurückgesetzt. 0 arbeitet durchgehend in voller Auflösung.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="304"/>
        <source>Placement: line breaks</source>
        <extracomment>subdivide-levelset placementLineBreaks label</extracomment>
        <translation>Verteilen: Zeilenumbrüche</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="306"/>
        <source>Automatic placement without &quot;set as text&quot;: read in rows left to right like text, jumping back at each row&apos;s end; off snakes through the shape so consecutive letters always touch.</source>
        <extracomment>subdivide-levelset placementLineBreaks description</extracomment>
        <translation>Automatische Platzierung ohne „als Text setzen“: in Zeilen von links nach rechts wie Text lesen und am Zeilenende zurückspringen; aus schlängelt sich durch die Form, sodass aufeinanderfolgende Buchstaben sich immer berühren.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="308"/>
        <source>Mean value warp</source>
        <extracomment>warp-meanvalue name</extracomment>
        <translation>Mittelwert-Verzerrung</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="310"/>
        <source>Warps a glyph into its subregion after Xu &amp; Kaplan 2007, §3.3: samples around the glyph&apos;s convex hull and around the region, Greene&apos;s convex partition of the region carried back onto the hull, and Hormann–Floater mean value coordinates inside each convex piece. The correspondence is either the paper&apos;s cyclic shift of arc-length samples or (default) one fitted to the region: a moment fit of the glyph, region samples carried back onto the hull radially, and the drawn outline blended towards the fit as far as the region allows.</source>
        <extracomment>warp-meanvalue description</extracomment>
        <translation>Verzerrt eine Glyphe in ihren Teilbereich nach Xu &amp; Kaplan 2007, §3.3: Abtastpunkte rund um die konvexe Hülle der Glyphe und rund um den Bereich, die konvexe Zerlegung des Bereichs nach Greene, zurück auf die Hülle übertragen, und Mittelwertkoordinaten nach Hormann–Floater in jedem konvexen Teilstück. Die Korrespondenz ist entweder die zyklische Verschiebung von Bogenlängen-Abtastpunkten aus dem Artikel oder (Vorgabe) eine an den Bereich angepasste: eine Momentenanpassung der Glyphe, radial zurück auf die Hülle übertragene Abtastpunkte des Bereichs und der gezeichnete Umriss, so weit der Bereich es zulässt, zur Anpassung hin überblendet.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="312"/>
        <source>Match points</source>
        <extracomment>warp-meanvalue matchPoints label</extracomment>
        <translation>Zuordnungspunkte</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="314"/>
        <source>How many points v_i are placed evenly by arc length along the glyph&apos;s outline (all contours, in proportion to their lengths) and warped to w_i for the matcher.</source>
        <extracomment>warp-meanvalue matchPoints description</extracomment>
        <translation>Wie viele Punkte v_i gleichmäßig nach Bogenlänge entlang des Umrisses der Glyphe verteilt (alle Konturen, im Verhältnis ihrer Längen) und für die Zuordnung zu w_i verzerrt werden.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="316"/>
        <source>Longest glyph edge</source>
        <extracomment>warp-meanvalue maxEdge label</extracomment>
        <translation>Längste Glyphenkante</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="318"/>
        <source>Glyph edges longer than this fraction of the convex hull&apos;s diagonal are subdivided before warping, so straight strokes bend smoothly with the warp.</source>
        <extracomment>warp-meanvalue maxEdge description</extracomment>
        <translation>Glyphenkanten, die länger als dieser Bruchteil der Diagonale der konvexen Hülle sind, werden vor dem Verzerren unterteilt, sodass sich gerade Striche mit der Verzerrung glatt biegen.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="320"/>
        <source>Smoothing across pieces</source>
        <extracomment>warp-meanvalue smoothing label</extracomment>
        <translation>Glättung über Teilstücke</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="322"/>
        <source>σ of a Gaussian, as a fraction of the convex hull&apos;s diagonal, that smooths the outline&apos;s displacement along each contour, rounding the corners the piecewise map draws where a stroke crosses from one convex piece into the next. 0 draws the piecewise map as it is.</source>
        <extracomment>warp-meanvalue smoothing description</extracomment>
        <translation>σ einer Gauß-Funktion, als Bruchteil der Diagonale der konvexen Hülle, die die Verschiebung des Umrisses entlang jeder Kontur glättet und so die Ecken abrundet, die die stückweise Abbildung dort zeichnet, wo ein Strich von einem konvexen Teilstück ins nächste übergeht. 0 zeichnet die stückweise Abbildung unverändert.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="324"/>
        <source>Correspondence</source>
        <extracomment>warp-meanvalue correspondence label</extracomment>
        <translation>Korrespondenz</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="326"/>
        <source>arclength: the paper&apos;s — n samples evenly around hull and region, paired by a cyclic shift. fitted: shift k turns the glyph by 2πk/n, fits its area moments to the region&apos;s, and carries each region sample back onto the hull along the ray from the hull&apos;s centroid; the hull is then only bent where the region differs from the fitted glyph.</source>
        <extracomment>warp-meanvalue correspondence description</extracomment>
        <translation>arclength: die des Artikels — n Abtastpunkte gleichmäßig rund um Hülle und Bereich, gepaart durch eine zyklische Verschiebung. fitted: Verschiebung k dreht die Glyphe um 2πk/n, passt ihre Flächenmomente an die des Bereichs an und überträgt jeden Abtastpunkt des Bereichs entlang des Strahls vom Schwerpunkt der Hülle zurück auf die Hülle; die Hülle wird dann nur dort gebogen, wo der Bereich von der angepassten Glyphe abweicht.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="328"/>
        <source>Largest stretch ratio</source>
        <extracomment>warp-meanvalue maxStretch label</extracomment>
        <translation>Größte Streckung</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="330"/>
        <source>Fitted correspondence: the largest ratio between the moment fit&apos;s stretches along the region&apos;s two principal axes. 1 keeps the glyph&apos;s proportions (a similarity).</source>
        <extracomment>warp-meanvalue maxStretch description</extracomment>
        <translation>Korrespondenz „fitted“: das größte Verhältnis zwischen den Streckungen der Momentenanpassung entlang der beiden Hauptachsen des Bereichs. 1 erhält die Proportionen der Glyphe (eine Ähnlichkeitsabbildung).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="332"/>
        <source>Fill</source>
        <extracomment>warp-meanvalue fill label</extracomment>
        <translation>Füllgrad</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="334"/>
        <source>Fitted correspondence: how far the drawn glyph follows the warp into every part of its subregion (1) rather than keeping the moment fit&apos;s undistorted shape (0). Points stay inside the subregion either way: where the fit sticks out, the glyph keeps the warp&apos;s shape.</source>
        <extracomment>warp-meanvalue fill description</extracomment>
        <translation>Korrespondenz „fitted“: wie weit die gezeichnete Glyphe der Verzerrung in jeden Teil ihres Teilbereichs folgt (1), statt die unverzerrte Form der Momentenanpassung zu behalten (0). Die Punkte bleiben in jedem Fall im Teilbereich: Wo die Anpassung herausragt, behält die Glyphe die Form der Verzerrung.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="336"/>
        <source>Keep inside</source>
        <extracomment>warp-meanvalue inscribe label</extracomment>
        <translation>Innen halten</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="338"/>
        <source>Fitted correspondence: the glyph&apos;s moment fit is shrunk until at least this share of its outline lies inside the subregion, so the letter keeps its own shape instead of being flattened where it would stick out. 0 keeps the moment fit&apos;s size.</source>
        <extracomment>warp-meanvalue inscribe description</extracomment>
        <translation>Angepasste Zuordnung: Die Momentanpassung der Glyphe wird verkleinert, bis mindestens dieser Anteil ihres Umrisses im Teilbereich liegt, damit der Buchstabe seine eigene Form behält, statt dort abgeflacht zu werden, wo er herausragen würde. 0 behält die Größe der Momentanpassung.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="340"/>
        <source>Largest turn (degrees)</source>
        <extracomment>warp-meanvalue maxTurn label</extracomment>
        <translation>Größte Drehung (Grad)</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="342"/>
        <source>Fitted correspondence: the glyph is tried turned by 0, ±360°/n, ±2·360°/n, … up to this angle either way (each turn is one shift). The matcher&apos;s rotation gate admits 45° by default; 180 tries every turn.</source>
        <extracomment>warp-meanvalue maxTurn description</extracomment>
        <translation>Korrespondenz „fitted“: Die Glyphe wird um 0, ±360°/n, ±2·360°/n, … bis zu diesem Winkel in beide Richtungen gedreht versucht (jede Drehung ist eine Verschiebung). Die Drehgrenze der Zuordnung lässt in der Vorgabe 45° zu; 180 versucht jede Drehung.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="344"/>
        <source>Scoring outline stride</source>
        <extracomment>warp-meanvalue scoringStride label</extracomment>
        <translation>Schrittweite des Bewertungsumrisses</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="346"/>
        <source>Fitted correspondence: the turns are ranked on every k-th point of the glyph&apos;s outline (its area corrected for the chords); the two cheapest and the drawn glyph use every point. 1 ranks on the whole outline (slower).</source>
        <extracomment>warp-meanvalue scoringStride description</extracomment>
        <translation>Korrespondenz „fitted“: Die Drehungen werden an jedem k-ten Punkt des Glyphenumrisses gereiht (seine Fläche um die Sehnen berichtigt); die zwei günstigsten und die gezeichnete Glyphe verwenden jeden Punkt. 1 reiht am ganzen Umriss (langsamer).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="348"/>
        <source>Scoring match point stride</source>
        <extracomment>warp-meanvalue scoringMatchStride label</extracomment>
        <translation>Schrittweite der Bewertungs-Vergleichspunkte</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="350"/>
        <source>Fitted correspondence: the turns are ranked on every k-th of the matcher&apos;s points (shape contexts of fewer points); the three cheapest and the drawn glyph are scored on all of them. 1 ranks on every point (slower).</source>
        <extracomment>warp-meanvalue scoringMatchStride description</extracomment>
        <translation>Korrespondenz „fitted“: Die Drehungen werden an jedem k-ten Vergleichspunkt gereiht (Formkontexte aus weniger Punkten); die drei günstigsten und die gezeichnete Glyphe werden an allen bewertet. 1 reiht an jedem Punkt (langsamer).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="352"/>
        <source>Search turns coarse to fine</source>
        <extracomment>warp-meanvalue coarseTurns label</extracomment>
        <translation>Drehungen grob bis fein suchen</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="354"/>
        <source>Fitted correspondence: every third turn is scored first, then the turns around the cheapest two; off scores every turn (slower, the same choice on every shape measured).</source>
        <extracomment>warp-meanvalue coarseTurns description</extracomment>
        <translation>Angepasste Korrespondenz: zuerst wird jede dritte Drehung bewertet, dann die Drehungen um die zwei günstigsten; aus bewertet jede Drehung (langsamer, dieselbe Wahl auf jeder gemessenen Form).</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="356"/>
        <source>Spine warp</source>
        <extracomment>warp-spine name</extracomment>
        <translation>Mittellinien-Verzerrung</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="358"/>
        <source>Places the glyph&apos;s centre line in its subregion and draws the letter again around it (the paper&apos;s future work, §6: pack zero-thickness drawings of letters and expand outward from them): the skeleton of the glyph (Zhang–Suen thinning, serifs and terminals pruned), upright, as large as it fits with room for its strokes, which are drawn with the letter&apos;s own stroke contrast, thinner near the subregion&apos;s boundary and heavier where it has room, without closing a counter.</source>
        <extracomment>warp-spine description</extracomment>
        <translation>Setzt die Mittellinie der Glyphe in ihr Teilgebiet und zeichnet den Buchstaben um sie herum neu (der Ausblick des Artikels, §6: Buchstaben ohne Strichstärke packen und von ihnen aus nach außen füllen): das Skelett der Glyphe (Zhang–Suen-Verdünnung, Serifen und Endungen gestutzt), aufrecht, so groß, wie es mit Platz für seine Striche passt; die Striche werden mit dem Strichkontrast des Buchstabens gezeichnet, dünner nahe dem Rand des Teilgebiets und kräftiger, wo Platz ist, ohne eine Punze zu schließen.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="360"/>
        <source>Offer spine letters</source>
        <extracomment>warp-spine offer label</extracomment>
        <translation>Mittellinien-Buchstaben anbieten</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="362"/>
        <source>Warp &amp; Match also tries every candidate glyph as a spine letter, and the cheapest of all is drawn (§3.4). Off by default: on the measured silhouettes the hull warp alone reads better.</source>
        <extracomment>warp-spine offer description</extracomment>
        <translation>Verzerren &amp; Zuordnen probiert jede Kandidatenglyphe auch als Mittellinien-Buchstaben, und die günstigste von allen wird gezeichnet (§3.4). Standardmäßig aus: auf den gemessenen Silhouetten liest sich die Hüllen-Verzerrung allein besser.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="364"/>
        <source>Largest weight</source>
        <extracomment>warp-spine weight label</extracomment>
        <translation>Größte Strichstärke</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="366"/>
        <source>The strokes may grow to this many times the letter&apos;s own stroke width where the subregion has room; 1 keeps the letter&apos;s weight. A heavier letter fills more of its subregion.</source>
        <extracomment>warp-spine weight description</extracomment>
        <translation>Die Striche dürfen, wo das Teilgebiet Platz hat, bis auf das so Vielfache der eigenen Strichstärke des Buchstabens wachsen; 1 behält die Strichstärke. Ein kräftigerer Buchstabe füllt mehr von seinem Teilgebiet.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="368"/>
        <source>Counters kept</source>
        <extracomment>warp-spine counters label</extracomment>
        <translation>Erhaltene Punzen</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="370"/>
        <source>The least share of its counters&apos; area (the holes of a, e, o) a thickened letter keeps; the weight stops growing before it closes them further.</source>
        <extracomment>warp-spine counters description</extracomment>
        <translation>Der kleinste Anteil an der Fläche seiner Punzen (der Löcher von a, e, o), den ein verstärkter Buchstabe behält; die Strichstärke wächst nicht weiter, bevor sie sie stärker schließt.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="372"/>
        <source>Spurs pruned</source>
        <extracomment>warp-spine spur label</extracomment>
        <translation>Gestutzte Sporne</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="374"/>
        <source>Branches of the centre line from a stroke&apos;s end shorter than this many stroke half-widths (serifs, terminals) are pruned: the spine letter keeps the strokes only.</source>
        <extracomment>warp-spine spur description</extracomment>
        <translation>Äste der Mittellinie an einem Strichende, die kürzer als so viele halbe Strichstärken sind (Serifen, Endungen), werden gestutzt: der Mittellinien-Buchstabe behält nur die Striche.</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="376"/>
        <source>Thinnest stroke</source>
        <extracomment>warp-spine thinnest label</extracomment>
        <translation>Dünnster Strich</translation>
    </message>
    <message>
        <location filename="plugin_metadata_strings.cpp" line="378"/>
        <source>Near the subregion&apos;s boundary a stroke is drawn thinner rather than leave it; never thinner than this share of its own width. The letter is placed as large as its centre line fits with that much room.</source>
        <extracomment>warp-spine thinnest description</extracomment>
        <translation>Nahe dem Rand des Teilgebiets wird ein Strich lieber dünner gezeichnet, als es zu verlassen; nie dünner als dieser Anteil seiner eigenen Breite. Der Buchstabe wird so groß gesetzt, wie seine Mittellinie mit so viel Platz passt.</translation>
    </message>
</context>
<context>
    <name>RegionPaths</name>
    <message>
        <location filename="../plugins/subdivide-levelset/region_paths.cpp" line="211"/>
        <source>Letter %1&apos;s subregion is too small to survive smoothing; its unsmoothed region is traced instead.</source>
        <translation>Der Teilbereich von Buchstabe %1 ist zu klein für die Glättung; stattdessen wird sein ungeglätteter Bereich nachgezeichnet.</translation>
    </message>
    <message numerus="yes">
        <location filename="../plugins/subdivide-levelset/region_paths.cpp" line="220"/>
        <source>%1 and %n more</source>
        <translation>
            <numerusform>%1 und %n weiterer</numerusform>
            <numerusform>%1 und %n weitere</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../plugins/subdivide-levelset/region_paths.cpp" line="222"/>
        <source>%n letters&apos; subregions are too small to survive smoothing (letters %1); their unsmoothed regions are traced instead.</source>
        <translation>
            <numerusform>Der Teilbereich von %n Buchstaben ist zu klein für die Glättung (Buchstabe %1); stattdessen wird sein ungeglätteter Bereich nachgezeichnet.</numerusform>
            <numerusform>Die Teilbereiche von %n Buchstaben sind zu klein für die Glättung (Buchstaben %1); stattdessen werden ihre ungeglätteten Bereiche nachgezeichnet.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>StageJobs</name>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="22"/>
        <source>Auto place 1 letter</source>
        <translation>1 Buchstaben verteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="22"/>
        <source>Auto place %1 letters</source>
        <translation>%1 Buchstaben verteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="27"/>
        <source>%1, 1 thin part drawn from the container</source>
        <translation>%1, 1 dünner Teil aus dem Behälter gezeichnet</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="28"/>
        <source>%1, %2 thin parts drawn from the container</source>
        <translation>%1, %2 dünne Teile aus dem Behälter gezeichnet</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="42"/>
        <source>Subdivide (no relaxation)</source>
        <translation>Unterteilen (ohne Relaxation)</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="43"/>
        <source>Subdivide (1 step)</source>
        <translation>Unterteilen (1 Schritt)</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="44"/>
        <source>Subdivide (%1 steps)</source>
        <translation>Unterteilen (%1 Schritte)</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="55"/>
        <source>%1, 1 locked glyph re-fitted</source>
        <translation>%1, 1 fixierte Glyphe neu eingepasst</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="56"/>
        <source>%1, %2 locked glyphs re-fitted or kept</source>
        <translation>%1, %2 fixierte Glyphen neu eingepasst oder behalten</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="57"/>
        <source>%1, 1 locked glyph kept</source>
        <translation>%1, 1 fixierte Glyphe behalten</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="57"/>
        <source>%1, %2 locked glyphs kept</source>
        <translation>%1, %2 fixierte Glyphen behalten</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="65"/>
        <source>there is no photo to segment: use File › New from Photo first</source>
        <translation>es gibt kein Foto zum Segmentieren: zuerst Datei › Neu aus Foto wählen</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="70"/>
        <source>draw at least one foreground and one background stroke first</source>
        <translation>zuerst mindestens einen Pinselstrich auf das Objekt und einen auf den Hintergrund malen</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="74"/>
        <source>the segmenter returned no mask of the photo&apos;s size</source>
        <translation>die Segmentierung lieferte keine Maske in der Größe des Fotos</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="77"/>
        <source>the segmentation found no object: add foreground strokes on it</source>
        <translation>die Segmentierung fand kein Objekt: weitere Pinselstriche auf das Objekt malen</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="80"/>
        <source>Segment the photo</source>
        <translation>Foto segmentieren</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="100"/>
        <source>Warp &amp; match 1 letter</source>
        <translation>1 Buchstaben verzerren &amp; zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="100"/>
        <source>Warp &amp; match %1 letters</source>
        <translation>%1 Buchstaben verzerren &amp; zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="103"/>
        <source>%1 (1 could not be matched)</source>
        <translation>%1 (1 Buchstabe nicht zugeordnet)</translation>
    </message>
    <message>
        <location filename="../app/editor/jobs/stage_jobs.cpp" line="104"/>
        <source>%1 (%2 could not be matched)</source>
        <translation>%1 (%2 Buchstaben nicht zugeordnet)</translation>
    </message>
</context>
<context>
    <name>callipack::app::CandidatesDialog</name>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="398"/>
        <source>Typefaces &amp; Cases</source>
        <translation>Schriftarten &amp; Schreibweisen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="405"/>
        <source>This project&apos;s candidate typefaces (§3.4), tried in this order. Warp &amp; Match again to use them.</source>
        <translation>Die Kandidaten-Schriftarten dieses Projekts (§3.4), in dieser Reihenfolge versucht. Erneut zuordnen, um sie zu verwenden.</translation>
    </message>
</context>
<context>
    <name>callipack::app::CanvasScene</name>
    <message>
        <location filename="../app/editor/canvas/canvas_scene.cpp" line="424"/>
        <source>Thin part, drawn from the container: Auto Place left it out of the packing (too narrow for a letter). Right-click to pack it too; edit its outline with the Nodes tool (N).</source>
        <translation>Dünner Teil, aus dem Container gezeichnet: Das automatische Verteilen hat ihn ausgelassen (zu schmal für einen Buchstaben). Rechtsklick, um ihn auch zu packen; seinen Umriss bearbeiten Sie mit dem Knoten-Werkzeug (N).</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene.cpp" line="431"/>
        <source>Forced cluster: the first letter to reach it takes all of it</source>
        <translation>Erzwungener Cluster: Der erste Buchstabe, der ihn erreicht, bekommt ihn ganz</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene.cpp" line="433"/>
        <source>Exclusion: no letter goes here</source>
        <translation>Ausschluss: Hier liegt kein Buchstabe</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene.cpp" line="434"/>
        <source>Word region: words %1 of the text are packed here, and only they</source>
        <translation>Wortbereich: Die Wörter %1 des Texts werden hier gepackt, und nur sie</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene.cpp" line="213"/>
        <location filename="../app/editor/canvas/canvas_scene_badges.cpp" line="125"/>
        <source>Drawn as plain ink: %1</source>
        <translation>Als einfache Tinte gezeichnet: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene.cpp" line="181"/>
        <source>drawing its style was cancelled; it is drawn again when its style, glyph or subregion changes</source>
        <translation>das Zeichnen seines Stils wurde abgebrochen; er wird wieder gezeichnet, sobald sich Stil, Glyphe oder Teilgebiet ändern</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene.cpp" line="211"/>
        <source>Its style is being drawn</source>
        <translation>Sein Stil wird gezeichnet</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_badges.cpp" line="93"/>
        <source>Stale: %1</source>
        <translation>Veraltet: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_badges.cpp" line="115"/>
        <source>Could not be matched: %1</source>
        <translation>Nicht zugeordnet: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_badges.cpp" line="138"/>
        <source>Torn: %1 pieces and %2 holes where the letter has %3 and %4</source>
        <translation>Zerrissen: %1 Teile und %2 Löcher, wo der Buchstabe %3 und %4 hat</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_badges.cpp" line="144"/>
        <source>Does not read: the judge reads no letter here</source>
        <translation>Nicht lesbar: der Prüfer liest hier keinen Buchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_badges.cpp" line="146"/>
        <source>Does not read: the judge reads it as ‘%1’</source>
        <translation>Nicht lesbar: der Prüfer liest es als ‚%1‘</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_layers.cpp" line="88"/>
        <source>&amp;Photo</source>
        <translation>&amp;Foto</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_layers.cpp" line="89"/>
        <source>&amp;Container</source>
        <translation>&amp;Container</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_layers.cpp" line="90"/>
        <source>S&amp;trokes</source>
        <translation>&amp;Pinselstriche</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_layers.cpp" line="91"/>
        <source>C&amp;onstraint Curves</source>
        <translation>&amp;Vorgabekurven</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_layers.cpp" line="92"/>
        <source>&amp;Subregions</source>
        <translation>&amp;Teilbereiche</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_layers.cpp" line="93"/>
        <source>&amp;Warped Glyphs</source>
        <translation>Verzerrte &amp;Glyphen</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_layers.cpp" line="94"/>
        <source>&amp;Guide Curves</source>
        <translation>Füh&amp;rungskurven</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas/canvas_scene_layers.cpp" line="95"/>
        <source>&amp;Letters</source>
        <translation>&amp;Buchstaben</translation>
    </message>
</context>
<context>
    <name>callipack::app::CorrespondencePlot</name>
    <message>
        <location filename="../app/editor/docks/correspondence_plot.cpp" line="19"/>
        <source>Δ over every correspondence of this candidate (Xu &amp; Kaplan, Fig. 9): click or use the arrow keys to see another</source>
        <translation>Δ über jede Zuordnung dieses Kandidaten (Xu &amp; Kaplan, Abb. 9): klicken oder mit den Pfeiltasten eine andere ansehen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/correspondence_plot.cpp" line="63"/>
        <source>Match again to see this candidate&apos;s correspondences</source>
        <translation>Erneut zuordnen, um die Zuordnungen dieses Kandidaten zu sehen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/correspondence_plot.cpp" line="119"/>
        <source>not scored</source>
        <translation>nicht bewertet</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/correspondence_plot.cpp" line="121"/>
        <source>shift %1 of %2 · Δ %3</source>
        <translation>Verschiebung %1 von %2 · Δ %3</translation>
    </message>
</context>
<context>
    <name>callipack::app::CurveTool</name>
    <message>
        <location filename="../app/editor/tools/curve_tool.cpp" line="95"/>
        <source>The %1 layer is hidden or locked (Layers dock)</source>
        <translation>Die Ebene „%1“ ist ausgeblendet oder gesperrt (Ebenen-Dock)</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/curve_tool.cpp" line="109"/>
        <source>Constraint curves need a container: segment the photo or open a container image first.</source>
        <translation>Vorgabekurven brauchen einen Container: Segmentieren Sie zuerst das Foto oder öffnen Sie ein Container-Bild.</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/curve_tool.cpp" line="116"/>
        <source>Start a guide curve on a glyph: it steers that glyph&apos;s strokes.</source>
        <translation>Beginnen Sie eine Führungskurve auf einer Glyphe: Sie lenkt deren Striche.</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/curve_tool.cpp" line="172"/>
        <source>Draw round the area: the lasso closes itself where you let go.</source>
        <translation>Umfahren Sie den Bereich: Das Lasso schließt sich, wo Sie loslassen.</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/curve_tool.cpp" line="184"/>
        <source>Draw round the words: the lasso closes itself where you let go.</source>
        <translation>Um die Wörter herum zeichnen: Das Lasso schließt sich, wo Sie loslassen.</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/curve_tool.cpp" line="200"/>
        <source>Draw the word region round the letters of its words, or select them first.</source>
        <translation>Den Wortbereich um die Buchstaben seiner Wörter zeichnen oder diese zuerst auswählen.</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/curve_tool.cpp" line="211"/>
        <source>Word %1 already has a word region: delete that one first (right-click it).</source>
        <translation>Wort %1 hat schon einen Wortbereich: diesen zuerst löschen (Rechtsklick darauf).</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/curve_tool.cpp" line="220"/>
        <source>Drag along the direction the strokes should follow.</source>
        <translation>Ziehen Sie in der Richtung, der die Striche folgen sollen.</translation>
    </message>
</context>
<context>
    <name>callipack::app::DocumentLifecycle</name>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="45"/>
        <source>Callipack projects (*.callipack)</source>
        <translation>Callipack-Projekte (*.callipack)</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="46"/>
        <source>All files (*)</source>
        <translation>Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="55"/>
        <source>Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="56"/>
        <source>The document “%1” has unsaved changes.</source>
        <translation>Das Dokument „%1“ hat ungespeicherte Änderungen.</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="58"/>
        <source>Do you want to save your changes?</source>
        <translation>Möchten Sie die Änderungen speichern?</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="101"/>
        <location filename="../app/editor/document_lifecycle.cpp" line="243"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="125"/>
        <location filename="../app/editor/document_lifecycle.cpp" line="399"/>
        <source>&lt;New document&gt;</source>
        <translation>&lt;Neues Dokument&gt;</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="127"/>
        <source>New project</source>
        <translation>Neues Projekt</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="135"/>
        <source>Open Project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="154"/>
        <source>Cannot Open Project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="155"/>
        <location filename="../app/editor/document_lifecycle.cpp" line="220"/>
        <source>Cannot open “%1”.</source>
        <translation>„%1“ kann nicht geöffnet werden.</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="163"/>
        <location filename="../app/editor/document_lifecycle.cpp" line="223"/>
        <location filename="../app/editor/document_lifecycle.cpp" line="395"/>
        <source>&lt;Opened %1&gt;</source>
        <translation>&lt;%1 geöffnet&gt;</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="165"/>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="182"/>
        <source>Save Project As</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="201"/>
        <source>Cannot Save Project</source>
        <translation>Projekt kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="202"/>
        <source>Cannot save “%1”.</source>
        <translation>„%1“ kann nicht gespeichert werden.</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="209"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="220"/>
        <source>Cannot Revert</source>
        <translation>Neu laden nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="225"/>
        <source>Reverted to %1</source>
        <translation>Auf %1 zurückgesetzt</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="297"/>
        <source>&amp;Clear Menu</source>
        <translation>Menü &amp;leeren</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="330"/>
        <source>Autosave failed: %1</source>
        <translation>Automatische Sicherung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="390"/>
        <source>Cannot Recover</source>
        <translation>Wiederherstellung nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="401"/>
        <source>Recover unsaved changes</source>
        <translation>Ungespeicherte Änderungen wiederherstellen</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="407"/>
        <source>Recovered unsaved changes</source>
        <translation>Ungespeicherte Änderungen wiederhergestellt</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="416"/>
        <source>Callipack did not close normally. Unsaved changes to %1 from %2 were kept.</source>
        <translation>Callipack wurde nicht normal beendet. Ungespeicherte Änderungen an %1 vom %2 wurden aufbewahrt.</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="417"/>
        <source>an untitled project</source>
        <translation>einem unbenannten Projekt</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="423"/>
        <source>Recovering them opens that project in place of %1.</source>
        <translation>Beim Wiederherstellen wird dieses Projekt anstelle von %1 geöffnet.</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="429"/>
        <source>Recover Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen wiederherstellen</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="430"/>
        <source>Recover</source>
        <translation>Wiederherstellen</translation>
    </message>
    <message>
        <location filename="../app/editor/document_lifecycle.cpp" line="431"/>
        <source>Discard Them</source>
        <translation>Verwerfen</translation>
    </message>
</context>
<context>
    <name>callipack::app::ExportDialog</name>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="23"/>
        <source>Export Options</source>
        <translation>Exportoptionen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="25"/>
        <source>Export to &lt;b&gt;%1&lt;/b&gt; (%2)</source>
        <translation>Export nach &lt;b&gt;%1&lt;/b&gt; (%2)</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="30"/>
        <source>Layers</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="31"/>
        <source>&amp;Container</source>
        <translation>&amp;Container</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="33"/>
        <source>&amp;Subregions</source>
        <translation>&amp;Teilbereiche</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="35"/>
        <source>&amp;Glyphs</source>
        <translation>&amp;Glyphen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="42"/>
        <source>&amp;Transparent background</source>
        <translation>Transparenter &amp;Hintergrund</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="44"/>
        <source>No white page behind the drawing</source>
        <translation>Keine weiße Seite hinter der Zeichnung</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="51"/>
        <source> ×</source>
        <translation> ×</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="52"/>
        <source>Output pixels per container pixel</source>
        <translation>Ausgabepixel je Container-Pixel</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="60"/>
        <source>&amp;Scale (PNG):</source>
        <translation>&amp;Skalierung (PNG):</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="64"/>
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/export_dialog.cpp" line="119"/>
        <source>%1 × %2 pixels</source>
        <translation>%1 × %2 Pixel</translation>
    </message>
</context>
<context>
    <name>callipack::app::LayersWidget</name>
    <message>
        <location filename="../app/editor/docks/layers_widget.cpp" line="32"/>
        <source>Layer</source>
        <translation>Ebene</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/layers_widget.cpp" line="32"/>
        <source>Lock</source>
        <translation>Sperre</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/layers_widget.cpp" line="36"/>
        <source>Tick to show a layer; lock it to keep the canvas tools off it</source>
        <translation>Ankreuzen, um eine Ebene zu zeigen; sperren, damit die Werkzeuge sie nicht ändern</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/layers_widget.cpp" line="44"/>
        <source>Nothing on the canvas edits this layer</source>
        <translation>Kein Werkzeug auf der Zeichenfläche bearbeitet diese Ebene</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/layers_widget.cpp" line="72"/>
        <source>Locked: the canvas tools leave it alone</source>
        <translation>Gesperrt: Die Werkzeuge lassen sie unverändert</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/layers_widget.cpp" line="72"/>
        <source>Unlocked</source>
        <translation>Entsperrt</translation>
    </message>
</context>
<context>
    <name>callipack::app::LettersWidget</name>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="87"/>
        <source>Letter</source>
        <translation>Buchstabe</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="87"/>
        <source>Typeface</source>
        <translation>Schriftart</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="87"/>
        <source>Glyph</source>
        <translation>Glyphe</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="87"/>
        <source>Shift</source>
        <translation>Versatz</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="87"/>
        <source>Δg</source>
        <translation>Δg</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="87"/>
        <source>Δo</source>
        <translation>Δo</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="87"/>
        <source>Reads</source>
        <translation>Lesbar</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="88"/>
        <source>Δa</source>
        <translation>Δa</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="88"/>
        <source>Δ</source>
        <translation>Δ</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="88"/>
        <source>Word</source>
        <translation>Wort</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="89"/>
        <source>The letter&apos;s word and line in the text</source>
        <translation>Wort und Zeile des Buchstabens im Text</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="94"/>
        <source>Type the text to pack: words, and lines on lines</source>
        <translation>Den zu packenden Text eingeben: Wörter, und Zeilen in Zeilen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="95"/>
        <source>The text to pack. Set Text (Ctrl+Return) sets it; letters of words you keep keep their places, styles and glyphs.</source>
        <translation>Der zu packende Text. „Text setzen“ (Strg+Eingabe) setzt ihn; Buchstaben von Wörtern, die bleiben, behalten ihre Plätze, Stile und Glyphen.</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="99"/>
        <source>Set Text</source>
        <translation>Text setzen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="101"/>
        <source>Set the text typed above (Ctrl+Return)</source>
        <translation>Den oben eingegebenen Text setzen (Strg+Eingabe)</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="106"/>
        <source>One case per word</source>
        <translation>Eine Schreibweise je Wort</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="105"/>
        <source>One case for the text</source>
        <translation>Eine Schreibweise für den Text</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="107"/>
        <source>Case per letter (the paper)</source>
        <translation>Schreibweise je Buchstabe (der Artikel)</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="108"/>
        <source>As typed</source>
        <translation>Wie eingegeben</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="109"/>
        <source>How each glyph&apos;s case is chosen among the candidate cases when letters are matched</source>
        <translation>Wie die Schreibweise jeder Glyphe unter den Kandidaten gewählt wird, wenn Buchstaben zugeordnet werden</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="112"/>
        <source>Rows</source>
        <translation>Zeilen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="113"/>
        <source>Columns</source>
        <translation>Spalten</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="114"/>
        <source>How Auto Place sets the text: in rows, or in columns from top to bottom, the first on the right (traditional vertical Chinese and Japanese)</source>
        <translation>Wie „Verteilen“ den Text setzt: in Zeilen oder in Spalten von oben nach unten, die erste rechts (traditionelles senkrechtes Chinesisch und Japanisch)</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="142"/>
        <source>Whether the glyph still reads as its letter: its pieces and holes, and what the legibility judge reads</source>
        <translation>Ob die Glyphe noch als ihr Buchstabe lesbar ist: ihre Teile und Löcher, und was der Lesbarkeitsprüfer liest</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="143"/>
        <source>Shape: mean χ² distance of shape contexts (§3.4)</source>
        <translation>Form: mittlere χ²-Distanz der Shape Contexts (§3.4)</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="144"/>
        <source>Orientation: |θ|/π of the rigid fit</source>
        <translation>Ausrichtung: |θ|/π der starren Anpassung</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="145"/>
        <source>Area: 1 − A_w/A_r</source>
        <translation>Fläche: 1 − A_w/A_r</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="146"/>
        <source>Total cost αΔg + βΔo + γΔa</source>
        <translation>Gesamtkosten αΔg + βΔo + γΔa</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="161"/>
        <source>Double-click a candidate (or press Enter) to draw it instead</source>
        <translation>Einen Kandidaten doppelklicken (oder Eingabe drücken), um ihn stattdessen zu zeichnen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="168"/>
        <source>&amp;Use This Correspondence</source>
        <translation>Diese &amp;Zuordnung verwenden</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="170"/>
        <source>Draw the selected candidate with the correspondence shown in the plot</source>
        <translation>Den gewählten Kandidaten mit der im Diagramm gezeigten Zuordnung zeichnen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="177"/>
        <source>&amp;Cases:</source>
        <translation>&amp;Schreibweisen:</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="184"/>
        <source>&amp;Flow:</source>
        <translation>&amp;Fluss:</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="313"/>
        <source>%1 · %2 (line %3)</source>
        <translation>%1 · %2 (Zeile %3)</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="316"/>
        <source>not matched</source>
        <translation>nicht zugeordnet</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="321"/>
        <source>Imported shape</source>
        <translation>Importierte Form</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="324"/>
        <source>shape</source>
        <translation>Form</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="326"/>
        <source> (edited)</source>
        <translation> (bearbeitet)</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="327"/>
        <source> (stale)</source>
        <translation> (veraltet)</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="329"/>
        <source>Stale: %1</source>
        <translation>Veraltet: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="335"/>
        <source>Locked: edited by hand. Later runs keep it; Unlock and Re-match (context menu) replaces it</source>
        <translation>Fixiert: von Hand bearbeitet. Spätere Läufe behalten sie; „Lösen und neu zuordnen“ (Kontextmenü) ersetzt sie</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="336"/>
        <source>Locked: your choice. Later runs keep it; Unlock Glyph or Unlock and Re-match (context menu) lets them change it</source>
        <translation>Fixiert: Ihre Wahl. Spätere Läufe behalten sie; „Fixierung lösen“ oder „Lösen und neu zuordnen“ (Kontextmenü) gibt sie frei</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="390"/>
        <source>Being checked</source>
        <translation>Wird geprüft</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="396"/>
        <source>torn</source>
        <translation>zerrissen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="397"/>
        <source>%1 pieces and %2 holes where the letter has %3 and %4</source>
        <translation>%1 Teile und %2 Löcher, wo der Buchstabe %3 und %4 hat</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="403"/>
        <source>whole</source>
        <translation>ganz</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="404"/>
        <source>The letter&apos;s pieces and holes; no legibility judge is loaded</source>
        <translation>Die Teile und Löcher des Buchstabens; kein Lesbarkeitsprüfer ist geladen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="405"/>
        <source>The letter&apos;s pieces and holes; the judge is not used: %1</source>
        <translation>Die Teile und Löcher des Buchstabens; der Prüfer wird nicht verwendet: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="408"/>
        <source>Reads as ‘%1’ (confidence %2 %)</source>
        <translation>Liest sich als ‚%1‘ (Sicherheit %2 %)</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="411"/>
        <source>The judge cannot tell: it has no data for this script, or the character is a mark (a period, a hyphen) that only its place on a line makes</source>
        <translation>Der Prüfer kann es nicht sagen: Er hat keine Daten für diese Schrift, oder das Zeichen ist ein Satzzeichen (ein Punkt, ein Bindestrich), das erst seine Stelle in der Zeile dazu macht</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="413"/>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="413"/>
        <source>as ‘%1’</source>
        <translation>als ‚%1‘</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="414"/>
        <source>The judge reads no letter here</source>
        <translation>Der Prüfer liest hier keinen Buchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="415"/>
        <source>The judge reads it as ‘%1’</source>
        <translation>Der Prüfer liest es als ‚%1‘</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget_candidates.cpp" line="76"/>
        <source>Warp and match (step 4) to see this letter&apos;s candidates.</source>
        <translation>Zuordnen (Schritt 4) ausführen, um die Kandidaten dieses Buchstabens zu sehen.</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget_candidates.cpp" line="82"/>
        <source>An imported shape has one candidate, itself:</source>
        <translation>Eine importierte Form hat einen Kandidaten, sich selbst:</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget_candidates.cpp" line="83"/>
        <source>Candidates for ‘%1’, cheapest first:</source>
        <translation>Kandidaten für ‚%1‘, günstigste zuerst:</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget_candidates.cpp" line="88"/>
        <source>Shape</source>
        <translation>Form</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget_candidates.cpp" line="95"/>
        <source> · spine</source>
        <translation> · Mittellinie</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget_candidates.cpp" line="97"/>
        <source> · torn</source>
        <translation> · zerrissen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget_candidates.cpp" line="99"/>
        <source>%1 ‘%2’, shift %3
Δg %4  Δo %5  Δa %6  Δ %7</source>
        <translation>%1 ‚%2‘, Versatz %3
Δg %4  Δo %5  Δa %6  Δ %7</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget_candidates.cpp" line="172"/>
        <source>Shift %1: Δg %2  Δo %3  Δa %4  Δ %5</source>
        <translation>Verschiebung %1: Δg %2  Δo %3  Δa %4  Δ %5</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="458"/>
        <source>&amp;Lock Glyphs</source>
        <translation>Glyphen &amp;fixieren</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="458"/>
        <source>&amp;Lock Glyph</source>
        <translation>Glyphe &amp;fixieren</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="462"/>
        <source>U&amp;nlock Glyphs</source>
        <translation>Fixierung der Glyphen &amp;lösen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="462"/>
        <source>U&amp;nlock Glyph</source>
        <translation>Fixierung &amp;lösen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="465"/>
        <source>Later runs may change it again; a glyph edited by hand stays locked</source>
        <translation>Spätere Läufe dürfen sie wieder ändern; eine von Hand bearbeitete Glyphe bleibt fixiert</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/letters_widget.cpp" line="467"/>
        <source>Unlock and &amp;Re-match</source>
        <translation>Lösen und &amp;neu zuordnen</translation>
    </message>
</context>
<context>
    <name>callipack::app::MainWindow</name>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="55"/>
        <source>SVG (*.svg)</source>
        <translation>SVG (*.svg)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="55"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="56"/>
        <source>PostScript (*.ps)</source>
        <translation>PostScript (*.ps)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="57"/>
        <source>Encapsulated PostScript (*.eps)</source>
        <translation>Encapsulated PostScript (*.eps)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="58"/>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="36"/>
        <source>Re-match Locked Glyphs?</source>
        <translation>Fixierte Glyphen neu zuordnen?</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="37"/>
        <source>The glyphs of %1 are locked: you picked, locked or edited them by hand. Warp and match them again, replacing them?</source>
        <translation>Die Glyphen von %1 sind fixiert: Sie haben sie gewählt, fixiert oder von Hand bearbeitet. Sie erneut verzerren und zuordnen und dabei ersetzen?</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="40"/>
        <source>Unlock and Re-match</source>
        <translation>Lösen und neu zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="41"/>
        <source>Keep Them</source>
        <translation>Behalten</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="50"/>
        <source>Keep Your Locked Glyphs?</source>
        <translation>Fixierte Glyphen behalten?</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="51"/>
        <source>One glyph is locked: you picked it in the candidate browser, locked it or edited it by hand. Subdividing again makes new subregions.</source>
        <translation>Eine Glyphe ist fixiert: Sie haben sie in der Kandidatenliste gewählt, fixiert oder von Hand bearbeitet. Erneutes Unterteilen erzeugt neue Teilbereiche.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="53"/>
        <source>%1 glyphs are locked: you picked them in the candidate browser, locked them or edited them by hand. Subdividing again makes new subregions.</source>
        <translation>%1 Glyphen sind fixiert: Sie haben sie in der Kandidatenliste gewählt, fixiert oder von Hand bearbeitet. Erneutes Unterteilen erzeugt neue Teilbereiche.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="57"/>
        <source>Re-fit keeps each choice and fits it to its letter&apos;s new subregion (a hand edit is moved and scaled with it); Keep leaves the glyphs exactly as they are. The other glyphs are dropped: Warp &amp; Match draws them again.</source>
        <translation>„Neu einpassen“ behält jede Wahl und passt sie in den neuen Teilbereich ihres Buchstabens ein (eine Bearbeitung von Hand wird mit ihm verschoben und skaliert); „Behalten“ lässt die Glyphen genau, wie sie sind. Die übrigen Glyphen entfallen: Verzerren &amp; Zuordnen zeichnet sie neu.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="60"/>
        <source>Re-fit to New Subregions</source>
        <translation>In neue Teilbereiche einpassen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="61"/>
        <source>Keep As They Are</source>
        <translation>Unverändert behalten</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="63"/>
        <source>Do not ask again (Preferences changes it)</source>
        <translation>Nicht mehr fragen (in den Einstellungen änderbar)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="97"/>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="97"/>
        <source>Start a new project</source>
        <translation>Ein neues Projekt beginnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="105"/>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="105"/>
        <source>Open a project file</source>
        <translation>Eine Projektdatei öffnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="107"/>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="107"/>
        <source>Save the project</source>
        <translation>Das Projekt speichern</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="109"/>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="110"/>
        <source>Save the project under a new name</source>
        <translation>Das Projekt unter einem neuen Namen speichern</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="137"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="137"/>
        <source>Quit Callipack</source>
        <translation>Callipack beenden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="247"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="250"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="160"/>
        <source>Zoom &amp;In</source>
        <translation>Ver&amp;größern</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="162"/>
        <source>Zoom &amp;Out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="164"/>
        <source>&amp;Fit to Window</source>
        <translation>An Fenster &amp;anpassen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="166"/>
        <source>&amp;Actual Size (100%)</source>
        <translation>&amp;Originalgröße (100 %)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="220"/>
        <source>&amp;About Callipack</source>
        <translation>Über &amp;Callipack</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="135"/>
        <source>Export the drawing as SVG, PDF, PostScript, EPS or PNG</source>
        <translation>Die Zeichnung als SVG, PDF, PostScript, EPS oder PNG exportieren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="135"/>
        <source>Export the drawing (Ctrl+E)</source>
        <translation>Die Zeichnung exportieren (Strg+E)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="173"/>
        <source>Auto &amp;Place</source>
        <translation>&amp;Verteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="174"/>
        <source>Spread the letters over the container in reading order</source>
        <translation>Die Buchstaben in Leserichtung über den Container verteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="176"/>
        <source>S&amp;tep</source>
        <translation>&amp;Schritt</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="177"/>
        <source>Subdivide the container with one relaxation step</source>
        <translation>Den Container mit einem Relaxationsschritt unterteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="177"/>
        <source>Subdivide with one relaxation step (F6)</source>
        <translation>Mit einem Relaxationsschritt unterteilen (F6)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="179"/>
        <source>&amp;Run</source>
        <translation>Aus&amp;führen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="180"/>
        <source>Subdivide, relaxing until the letters settle</source>
        <translation>Unterteilen und relaxieren, bis die Buchstaben zur Ruhe kommen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="181"/>
        <source>Subdivide, relaxing until the letters settle (Shift+F6)</source>
        <translation>Unterteilen und relaxieren, bis die Buchstaben ruhen (Umschalt+F6)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="183"/>
        <source>&amp;Warp &amp;&amp; Match</source>
        <translation>&amp;Zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="184"/>
        <source>Warp and match the selected letters, or all when none is selected</source>
        <translation>Die ausgewählten Buchstaben verzerren und zuordnen, oder alle, wenn keiner ausgewählt ist</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="185"/>
        <source>Warp and match the selected letters, or all (F7)</source>
        <translation>Die ausgewählten oder alle Buchstaben verzerren und zuordnen (F7)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="446"/>
        <location filename="../app/editor/main_window_actions.cpp" line="186"/>
        <source>Warp &amp;&amp; Match</source>
        <translation>Verzerren &amp;&amp; Zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="197"/>
        <source>Edit &amp;Nodes</source>
        <translation>&amp;Knoten bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="201"/>
        <source>Edit the nodes of subregions and glyphs (N)</source>
        <translation>Die Knoten von Teilbereichen und Glyphen bearbeiten (N)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="188"/>
        <source>&amp;Move Letters</source>
        <translation>Buchstaben &amp;bewegen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="189"/>
        <source>Drag letters to move them; Ctrl+wheel scales, Ctrl+Shift+wheel turns</source>
        <translation>Buchstaben ziehen, um sie zu bewegen; Strg+Mausrad skaliert, Strg+Umschalt+Mausrad dreht</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="190"/>
        <source>Move, scale and turn letters (V)</source>
        <translation>Buchstaben bewegen, skalieren und drehen (V)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="191"/>
        <source>&amp;Object Brush</source>
        <translation>&amp;Objektpinsel</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="192"/>
        <source>Paint over the object to extract (red strokes)</source>
        <translation>Über das freizustellende Objekt malen (rote Pinselstriche)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="192"/>
        <source>Mark the object on the photo (F)</source>
        <translation>Das Objekt auf dem Foto markieren (F)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="194"/>
        <source>&amp;Background Brush</source>
        <translation>&amp;Hintergrundpinsel</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="195"/>
        <source>Paint over the background around the object (blue strokes)</source>
        <translation>Über den Hintergrund um das Objekt malen (blaue Pinselstriche)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="195"/>
        <source>Mark the background on the photo (B)</source>
        <translation>Den Hintergrund auf dem Foto markieren (B)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="202"/>
        <source>&amp;Cluster Lasso</source>
        <translation>&amp;Cluster-Lasso</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="204"/>
        <source>Force an area into one letter&apos;s subregion (C)</source>
        <translation>Einen Bereich dem Teilbereich eines Buchstabens zuweisen (C)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="205"/>
        <source>E&amp;xclusion Lasso</source>
        <translation>&amp;Ausschluss-Lasso</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="207"/>
        <source>Keep letters out of an area (X)</source>
        <translation>Buchstaben aus einem Bereich fernhalten (X)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="211"/>
        <source>&amp;Guide Curve</source>
        <translation>&amp;Führungskurve</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="213"/>
        <source>Steer the strokes of a glyph&apos;s style (G)</source>
        <translation>Die Striche des Glyphenstils lenken (G)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="146"/>
        <source>Clear Constraint C&amp;urves</source>
        <translation>Vorgabekurven &amp;entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="147"/>
        <source>Remove every forced-cluster and exclusion curve</source>
        <translation>Alle Kurven für erzwungene Cluster und Ausschlüsse entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="170"/>
        <source>Cut the object your brush strokes mark out of the photo: it becomes the container</source>
        <translation>Das Objekt, das Ihre Pinselstriche markieren, aus dem Foto lösen: Es wird zum Container</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="103"/>
        <location filename="../app/editor/main_window_frame.cpp" line="468"/>
        <source>Text</source>
        <translation>Text</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="232"/>
        <source>&amp;Deselect All Letters</source>
        <translation>A&amp;uswahl aufheben</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="393"/>
        <source>Silhouette</source>
        <translation>Silhouette</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="394"/>
        <source>Brightness</source>
        <translation>Helligkeit</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="395"/>
        <source>Silhouette: the blurred object mask. Brightness: the blurred object thresholded by how dark it is, so lighter parts inside it become holes (Xu &amp; Kaplan, Fig. 3)</source>
        <translation>Silhouette: die weichgezeichnete Objektmaske. Helligkeit: das weichgezeichnete Objekt nach seiner Dunkelheit geschwellt, sodass hellere Stellen darin zu Löchern werden (Xu &amp; Kaplan, Abb. 3)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="469"/>
        <source>The text to pack; Enter sets it. “↵” separates lines (the Text dock edits them as lines).</source>
        <translation>Der zu packende Text; Eingabe setzt ihn. „↵“ trennt Zeilen (das Text-Dock bearbeitet sie als Zeilen).</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="385"/>
        <source>Type a text to pack.</source>
        <translation>Einen zu packenden Text eingeben.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="387"/>
        <source>This text cannot be packed: %1.</source>
        <translation>Dieser Text kann nicht gepackt werden: %1.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="417"/>
        <location filename="../app/editor/main_window.cpp" line="422"/>
        <source>Cannot Set the Text</source>
        <translation>Text kann nicht gesetzt werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="134"/>
        <source>&amp;Export…</source>
        <translation>&amp;Export…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="198"/>
        <source>Click a glyph or a subregion, then drag its nodes; double-click its outline to add a node, Delete removes one, S makes it smooth or a corner; editing a subregion re-matches its letter</source>
        <translation>Eine Glyphe oder einen Teilbereich anklicken und seine Knoten ziehen; Doppelklick auf den Umriss fügt einen Knoten ein, Entf löscht einen, S macht ihn glatt oder zur Ecke; ein bearbeiteter Teilbereich ordnet seinen Buchstaben neu zu</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="203"/>
        <source>Draw round an area one letter must take whole (a forced cluster)</source>
        <translation>Um einen Bereich zeichnen, den ein Buchstabe ganz einnehmen muss (ein erzwungener Cluster)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="206"/>
        <source>Draw round an area no letter may enter; it is drawn solid from the container</source>
        <translation>Um einen Bereich zeichnen, den kein Buchstabe betreten darf; er wird voll aus dem Container gezeichnet</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="208"/>
        <source>&amp;Word Region Lasso</source>
        <translation>Wortbere&amp;ich-Lasso</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="209"/>
        <source>Draw round the letters of one or more words: they are packed in that part of the figure, and only they</source>
        <translation>Um die Buchstaben eines oder mehrerer Wörter zeichnen: Sie werden in diesem Teil der Figur gepackt, und nur sie</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="210"/>
        <source>Give words a part of the figure of their own (W)</source>
        <translation>Wörtern einen eigenen Teil der Figur geben (W)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="212"/>
        <source>Drag across a glyph along the direction its strokes should follow (Streamlines style)</source>
        <translation>Über eine Glyphe in der Richtung ziehen, der ihre Striche folgen sollen (Stil Stromlinien)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="153"/>
        <source>Clear 1 constraint curve</source>
        <translation>1 Vorgabekurve entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="154"/>
        <source>Clear %1 constraint curves</source>
        <translation>%1 Vorgabekurven entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="190"/>
        <source>Move</source>
        <translation>Bewegen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="204"/>
        <source>Cluster</source>
        <translation>Cluster</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="207"/>
        <source>Exclude</source>
        <translation>Ausschluss</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="210"/>
        <source>Words</source>
        <translation>Wörter</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="201"/>
        <source>Nodes</source>
        <translation>Knoten</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="213"/>
        <source>Guide</source>
        <translation>Führung</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="329"/>
        <source>%1 (the %2 layer was hidden: shown)</source>
        <translation>%1 (die Ebene %2 war ausgeblendet: eingeblendet)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="330"/>
        <source>%1 (the %2 layers were hidden: shown)</source>
        <translation>%1 (die Ebenen %2 waren ausgeblendet: eingeblendet)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="330"/>
        <source> and </source>
        <translation> und </translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="169"/>
        <source>&amp;Segment</source>
        <translation>&amp;Segmentieren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="171"/>
        <source>Segment the photo with the chosen method (F5)</source>
        <translation>Das Foto mit der gewählten Methode segmentieren (F5)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="112"/>
        <source>Re&amp;vert</source>
        <translation>Neu &amp;laden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="113"/>
        <source>Reload the saved file, dropping the unsaved changes</source>
        <translation>Die gespeicherte Datei neu laden und die ungespeicherten Änderungen verwerfen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="118"/>
        <source>Revert</source>
        <translation>Neu laden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="119"/>
        <source>Drop the unsaved changes and reload “%1”?</source>
        <translation>Die ungespeicherten Änderungen verwerfen und „%1“ neu laden?</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="99"/>
        <source>New from &amp;Photo…</source>
        <translation>Neu aus F&amp;oto…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="100"/>
        <source>Start a project from a photo to segment</source>
        <translation>Ein Projekt aus einem zu segmentierenden Foto beginnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="101"/>
        <source>New from Photo</source>
        <translation>Neu aus Foto</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="61"/>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.webp)</source>
        <translation>Bilder (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.webp)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="102"/>
        <source>New from &amp;Container Image…</source>
        <translation>Neu aus &amp;Container-Bild…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="103"/>
        <source>Start a project from a silhouette (dark or opaque inside)</source>
        <translation>Ein Projekt aus einer Silhouette beginnen (innen dunkel oder deckend)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="104"/>
        <source>New from Container Image</source>
        <translation>Neu aus Container-Bild</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="218"/>
        <source>About &amp;Plugins…</source>
        <translation>Über &amp;Plugins…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="215"/>
        <source>&amp;User Guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="216"/>
        <source>The user guide, with the steps, the tools and what each setting does</source>
        <translation>Das Benutzerhandbuch: die Schritte, die Werkzeuge und was jede Einstellung bewirkt</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="276"/>
        <source>Re-run on Setting &amp;Changes</source>
        <translation>Bei &amp;Änderungen neu berechnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="278"/>
        <source>A change in Stage Settings runs again what it makes out of date: the subdivision and the matching, or the matching</source>
        <translation>Eine Änderung der Stufeneinstellungen berechnet neu, was sie veraltet: die Unterteilung und die Zuordnung oder nur die Zuordnung</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="125"/>
        <source>&amp;Import Shape as Letter…</source>
        <translation>Form als Buchstaben &amp;importieren…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="126"/>
        <source>Add an SVG drawing (a symbol, a seal character) to the word as a letter</source>
        <translation>Eine SVG-Zeichnung (ein Symbol, ein Siegelzeichen) als Buchstaben an das Wort anfügen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="129"/>
        <source>Import Shape as Letter</source>
        <translation>Form als Buchstaben importieren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="130"/>
        <source>SVG drawings (*.svg)</source>
        <translation>SVG-Zeichnungen (*.svg)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="140"/>
        <source>Pre&amp;ferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="141"/>
        <source>Typefaces and matching weights for new projects, autosave</source>
        <translation>Schriftarten und Zuordnungsgewichte für neue Projekte, automatische Sicherung</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="143"/>
        <source>&amp;Typefaces &amp;&amp; Cases…</source>
        <translation>Schrif&amp;tarten &amp;&amp; Schreibweisen…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_actions.cpp" line="144"/>
        <source>The typefaces and cases this project&apos;s letters are matched with</source>
        <translation>Die Schriftarten und Schreibweisen, mit denen die Buchstaben dieses Projekts zugeordnet werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="276"/>
        <source>Cannot Use This Typeface</source>
        <translation>Schriftart nicht verwendbar</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="276"/>
        <source>“%1”: %2</source>
        <translation>„%1“: %2</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="90"/>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="94"/>
        <source>&lt;New document&gt;</source>
        <translation>&lt;Neues Dokument&gt;</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="97"/>
        <source>Stage Settings</source>
        <translation>Stufeneinstellungen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="110"/>
        <source>Cannot Use This Candidate</source>
        <translation>Kandidat nicht verwendbar</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="142"/>
        <source>Style</source>
        <translation>Stil</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="147"/>
        <source>Transform</source>
        <translation>Transformation</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="170"/>
        <source>Layers</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="191"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="196"/>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="209"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="224"/>
        <source>Select &amp;All Letters</source>
        <translation>A&amp;lle Buchstaben auswählen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="227"/>
        <source>Select every letter</source>
        <translation>Jeden Buchstaben auswählen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="235"/>
        <source>Select no letter (Warp &amp; Match then works on all)</source>
        <translation>Keinen Buchstaben auswählen (Verzerren &amp; Zuordnen arbeitet dann mit allen)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="240"/>
        <source>Main Toolbar</source>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="251"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="253"/>
        <source>&amp;History</source>
        <translation>&amp;Verlauf</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="257"/>
        <source>&amp;Stage Settings</source>
        <translation>&amp;Stufeneinstellungen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="260"/>
        <source>&amp;Word &amp;&amp; Letters</source>
        <translation>&amp;Wort &amp;&amp; Buchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="263"/>
        <source>St&amp;yle</source>
        <translation>S&amp;til</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="266"/>
        <source>T&amp;ransform</source>
        <translation>Transfo&amp;rmation</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="269"/>
        <source>Layers &amp;Dock</source>
        <translation>Ebenen&amp;fenster</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="272"/>
        <source>&amp;Toolbar</source>
        <translation>Werkzeug&amp;leiste</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="275"/>
        <source>&amp;Layers</source>
        <translation>&amp;Ebenen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="283"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="392"/>
        <location filename="../app/editor/main_window_frame.cpp" line="308"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="309"/>
        <source>Stop the running stage; the project stays as it was</source>
        <translation>Die laufende Stufe abbrechen; das Projekt bleibt unverändert</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="319"/>
        <source>Stop Drawing Styles</source>
        <translation>Stile nicht weiter zeichnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="320"/>
        <source>Show the glyphs still being styled as plain ink; each is styled again when its style, glyph or subregion changes</source>
        <translation>Die Glyphen, deren Stil noch gezeichnet wird, als schlichte Tinte zeigen; jede wird wieder gestaltet, sobald sich ihr Stil, ihre Glyphe oder ihr Teilgebiet ändern</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="325"/>
        <source>Drawing the style of 1 glyph…</source>
        <translation>Der Stil von 1 Glyphe wird gezeichnet …</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="326"/>
        <source>Drawing the style of %1 glyphs…</source>
        <translation>Der Stil von %1 Glyphen wird gezeichnet …</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="302"/>
        <source>%1%</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="307"/>
        <source>x %1, y %2</source>
        <translation>x %1, y %2</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="159"/>
        <location filename="../app/editor/main_window_files.cpp" line="238"/>
        <source>Cannot Open Image</source>
        <translation>Bild kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="132"/>
        <source>About Callipack</source>
        <translation>Über Callipack</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="133"/>
        <source>&lt;h3&gt;Callipack %1&lt;/h3&gt;&lt;p&gt;An editor for calligraphic packings: the letters of a word, warped so that together they fill a shape.&lt;/p&gt;&lt;p&gt;After J. Xu and C. S. Kaplan, “Calligraphic Packing”, &lt;i&gt;Graphics Interface 2007&lt;/i&gt;.&lt;/p&gt;&lt;p&gt;Licensed under the GNU General Public License, version 3 or later.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Callipack %1&lt;/h3&gt;&lt;p&gt;Ein Editor für kalligrafische Packungen: die Buchstaben eines Worts, so verzerrt, dass sie zusammen eine Form füllen.&lt;/p&gt;&lt;p&gt;Nach J. Xu und C. S. Kaplan, „Calligraphic Packing“, &lt;i&gt;Graphics Interface 2007&lt;/i&gt;.&lt;/p&gt;&lt;p&gt;Lizenziert unter der GNU General Public License, Version 3 oder später.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="159"/>
        <source>No User Guide</source>
        <translation>Kein Benutzerhandbuch</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="160"/>
        <source>The user guide is not installed: it is share/doc/callipack/user-guide.md beside the program&apos;s bin folder (%1).</source>
        <translation>Das Benutzerhandbuch ist nicht installiert: Es liegt als share/doc/callipack/user-guide.md neben dem bin-Ordner des Programms (%1).</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_dialogs.cpp" line="169"/>
        <source>Callipack User Guide</source>
        <translation>Callipack-Benutzerhandbuch</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="341"/>
        <source>Container</source>
        <translation>Container</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="346"/>
        <source>Workflow</source>
        <translation>Arbeitsablauf</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="358"/>
        <source>1 Container</source>
        <translation>1 Container</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="365"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="366"/>
        <source>Brush size, in photo pixels</source>
        <translation>Pinselgröße in Fotopixeln</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="372"/>
        <source>The segmentation method</source>
        <translation>Die Segmentierungsmethode</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="382"/>
        <source>σ </source>
        <translation>σ </translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="383"/>
        <source>Blur of the object before the threshold, in pixels: more smooths the container&apos;s outline</source>
        <translation>Weichzeichnung des Objekts vor dem Schwellenwert, in Pixeln: mehr glättet den Umriss des Containers</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="387"/>
        <source>threshold </source>
        <translation>Schwelle </translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="388"/>
        <source>Lower grows the container, higher shrinks it (128 keeps the mask&apos;s edge)</source>
        <translation>Niedriger vergrößert den Container, höher verkleinert ihn (128 behält den Rand der Maske)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="438"/>
        <source>That would leave the container empty</source>
        <translation>Damit bliebe der Container leer</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="464"/>
        <source>2 Letters</source>
        <translation>2 Buchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="491"/>
        <source>3 Subdivide</source>
        <translation>3 Unterteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="497"/>
        <source>4 Warp &amp; match</source>
        <translation>4 Verzerren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="501"/>
        <source>5 Style</source>
        <translation>5 Stil</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="504"/>
        <source>6 Export</source>
        <translation>6 Export</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_frame.cpp" line="507"/>
        <source>&amp;Stages</source>
        <translation>&amp;Stufen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="58"/>
        <source>no plugin &apos;%1&apos; is loaded</source>
        <translation>kein Plugin „%1“ geladen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="65"/>
        <source>The settings of %1 are not valid: %2</source>
        <translation>Die Einstellungen von %1 sind ungültig: %2</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="403"/>
        <source>The character U+FFFC stands for an imported shape; add shapes with File › Import Shape as Letter.</source>
        <translation>Das Zeichen U+FFFC steht für eine importierte Form; Formen fügen Sie mit Datei › Form als Buchstaben importieren hinzu.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="423"/>
        <source>Now place the letters: drag them, or Auto Place</source>
        <translation>Jetzt die Buchstaben platzieren: ziehen oder verteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="74"/>
        <source>The project has no container yet.</source>
        <translation>Das Projekt hat noch keinen Container.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="76"/>
        <source>Type a word first.</source>
        <translation>Zuerst ein Wort eingeben.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="90"/>
        <source>Cannot Place the Letters</source>
        <translation>Buchstaben können nicht platziert werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="110"/>
        <location filename="../app/editor/main_window_stages.cpp" line="118"/>
        <source>Cannot Subdivide</source>
        <translation>Unterteilen nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="156"/>
        <location filename="../app/editor/main_window_stages.cpp" line="162"/>
        <location filename="../app/editor/main_window_stages.cpp" line="171"/>
        <source>Cannot Warp and Match</source>
        <translation>Verzerren und Zuordnen nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="156"/>
        <source>The container is not subdivided yet: run step 3 first.</source>
        <translation>Der Container ist noch nicht unterteilt: zuerst Schritt 3 ausführen.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="201"/>
        <source>Nothing to match: every glyph is locked (Unlock and Re-match in the letters list)</source>
        <translation>Nichts zuzuordnen: Jede Glyphe ist fixiert („Lösen und neu zuordnen“ in der Buchstabenliste)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="206"/>
        <source>1 locked glyph kept (%1); Unlock and Re-match it in the letters list</source>
        <translation>1 fixierte Glyphe behalten (%1); „Lösen und neu zuordnen“ in der Buchstabenliste ordnet sie neu zu</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="207"/>
        <source>%1 locked glyphs kept (%2); Unlock and Re-match them in the letters list</source>
        <translation>%1 fixierte Glyphen behalten (%2); „Lösen und neu zuordnen“ in der Buchstabenliste ordnet sie neu zu</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="215"/>
        <source>Nothing to match: every chosen glyph was edited by hand</source>
        <translation>Nichts zuzuordnen: Jede gewählte Glyphe wurde von Hand bearbeitet</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="201"/>
        <source>Cannot Import the Shape</source>
        <translation>Die Form kann nicht importiert werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="220"/>
        <source>Import shape ‘%1’</source>
        <translation>Form ‚%1‘ importieren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="223"/>
        <source>Imported “%1” as the word&apos;s last letter: place it, then subdivide</source>
        <translation>„%1“ als letzten Buchstaben des Worts importiert: platzieren Sie ihn, dann unterteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="285"/>
        <source>Stale subregions.</source>
        <translation>Veraltete Teilbereiche.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="286"/>
        <source>The settings changed and some glyphs are locked, so nothing was run over them. Subdivide again (step 3) when you are ready.</source>
        <translation>Die Einstellungen haben sich geändert, und einige Glyphen sind fixiert; deshalb wurde nichts über sie hinweg berechnet. Erneut unterteilen (Schritt 3), wenn Sie so weit sind.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="288"/>
        <source>Subdivide Now</source>
        <translation>Jetzt unterteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="356"/>
        <source>the container changed after the letters were subdivided: subdivide again (step 3)</source>
        <translation>der Container hat sich nach dem Unterteilen geändert: erneut unterteilen (Schritt 3)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="358"/>
        <source>the Subdivision settings changed after the letters were subdivided: subdivide again (step 3)</source>
        <translation>die Einstellungen der Unterteilung haben sich nach dem Unterteilen geändert: erneut unterteilen (Schritt 3)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="369"/>
        <source>the Warp &amp; Match settings or the candidates changed after matching: Warp &amp; Match again (F7)</source>
        <translation>die Einstellungen von Verzerren &amp; Zuordnen oder die Kandidaten haben sich nach dem Zuordnen geändert: erneut verzerren und zuordnen (F7)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="380"/>
        <source>Cannot Segment</source>
        <translation>Segmentieren nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="384"/>
        <source>The Container layer is locked (Layers dock)</source>
        <translation>Die Ebene Container ist gesperrt (Ebenenfenster)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="390"/>
        <source>No segmentation plugin is loaded (see Help › About Plugins).</source>
        <translation>Kein Segmentierungs-Plugin geladen (siehe Hilfe › Über Plugins).</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="245"/>
        <source>Cannot Use as Container</source>
        <translation>Als Container nicht verwendbar</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="251"/>
        <source>&lt;New from %1&gt;</source>
        <translation>&lt;Neu aus %1&gt;</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="263"/>
        <source>New project from the container %1</source>
        <translation>Neues Projekt aus dem Container %1</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="264"/>
        <source>New project from the photo %1: mark the object (F) and the background (B), then Segment (F5)</source>
        <translation>Neues Projekt aus dem Foto %1: Objekt (F) und Hintergrund (B) markieren, dann segmentieren (F5)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="328"/>
        <source>a stage plugin</source>
        <translation>ein Stufen-Plugin</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="333"/>
        <source>a style plugin</source>
        <translation>ein Stil-Plugin</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="434"/>
        <source>&amp;Warp &amp;&amp; Match the Selected Letter</source>
        <translation>Den ausgewählten Buchstaben &amp;zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="435"/>
        <source>Warp and match the selected letter (F7); click an empty place to select none</source>
        <translation>Den ausgewählten Buchstaben verzerren und zuordnen (F7); ein Klick auf eine leere Stelle hebt die Auswahl auf</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="437"/>
        <source>&amp;Warp &amp;&amp; Match %1 Selected Letters</source>
        <translation>%1 ausgewählte Buchstaben &amp;zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="438"/>
        <source>Warp and match the %1 selected letters (F7); click an empty place to select none</source>
        <translation>Die %1 ausgewählten Buchstaben verzerren und zuordnen (F7); ein Klick auf eine leere Stelle hebt die Auswahl auf</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="440"/>
        <source>&amp;Warp &amp;&amp; Match the Letter</source>
        <translation>Den Buchstaben &amp;zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="441"/>
        <source>Warp and match the letter (F7)</source>
        <translation>Den Buchstaben verzerren und zuordnen (F7)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="443"/>
        <source>&amp;Warp &amp;&amp; Match All %1 Letters</source>
        <translation>Alle %1 Buchstaben &amp;zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="444"/>
        <source>Warp and match all %1 letters (F7); select letters to match only them</source>
        <translation>Alle %1 Buchstaben verzerren und zuordnen (F7); ausgewählte Buchstaben werden allein zugeordnet</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="475"/>
        <source>Pack This Thin Part Too</source>
        <translation>Diesen dünnen Teil auch packen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="476"/>
        <source>Delete Forced Cluster</source>
        <translation>Erzwungene Gruppe löschen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="477"/>
        <source>Delete Word Region</source>
        <translation>Wortbereich löschen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="478"/>
        <source>Delete Exclusion Curve</source>
        <translation>Ausschlusskurve löschen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="482"/>
        <source>Remove the exclusion Auto Place drew round this part; subdivide again to give it to a letter</source>
        <translation>Den Ausschluss entfernen, den das automatische Verteilen um diesen Teil gezogen hat; erneut unterteilen, um ihn einem Buchstaben zu geben</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="483"/>
        <source>Remove this curve; subdivide again to see the change</source>
        <translation>Diese Kurve entfernen; erneut unterteilen, um die Änderung zu sehen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="468"/>
        <source>Canceling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="475"/>
        <source>Working… %p%</source>
        <translation>Läuft… %p %</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="487"/>
        <source>%p%</source>
        <translation>%p %</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="502"/>
        <source>The project changed while “%1” ran; its result was discarded.</source>
        <translation>Das Projekt hat sich geändert, während „%1“ lief; das Ergebnis wurde verworfen.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="514"/>
        <source>Done: %1</source>
        <translation>Fertig: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="518"/>
        <location filename="../app/editor/main_window_stages.cpp" line="529"/>
        <source>Done: %1; %2</source>
        <translation>Fertig: %1; %2</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="521"/>
        <source>1 glyph dropped</source>
        <translation>1 Glyphe entfallen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="521"/>
        <source>%1 glyphs dropped</source>
        <translation>%1 Glyphen entfallen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="523"/>
        <source> (Warp &amp; Match draws them in the new subregions)</source>
        <translation> (Verzerren &amp; Zuordnen zeichnet sie in den neuen Teilbereichen)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="526"/>
        <source>; ‘%1’ could not be re-fitted and is kept as it was: %2</source>
        <translation>; ‚%1‘ ließ sich nicht neu einpassen und bleibt, wie es war: %2</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="536"/>
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="539"/>
        <source>‘%1’ (letter %2)</source>
        <translation>‚%1‘ (Buchstabe %2)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="542"/>
        <source>%1 could not be matched: %2 (marked on the canvas)</source>
        <translation>%1 konnte nicht zugeordnet werden: %2 (auf der Fläche markiert)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="543"/>
        <source>%1 letters could not be matched, %2 first: %3 (marked on the canvas)</source>
        <translation>%1 Buchstaben konnten nicht zugeordnet werden, zuerst %2: %3 (auf der Fläche markiert)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_stages.cpp" line="549"/>
        <source>Canceled; the project is unchanged</source>
        <translation>Abgebrochen; das Projekt ist unverändert</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="278"/>
        <source>Export Drawing</source>
        <translation>Zeichnung exportieren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="348"/>
        <source>Cannot Export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="351"/>
        <source>There is nothing to export yet.</source>
        <translation>Es gibt noch nichts zu exportieren.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="384"/>
        <source>There is not enough memory to export this drawing.</source>
        <translation>Für den Export dieser Zeichnung reicht der Speicher nicht.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="388"/>
        <source>The export failed with an unknown error.</source>
        <translation>Der Export ist mit einem unbekannten Fehler gescheitert.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="392"/>
        <source>Drawing the styles…</source>
        <translation>Die Stile werden gezeichnet…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="394"/>
        <source>Exporting “%1”</source>
        <translation>„%1“ wird exportiert</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="402"/>
        <source>Stopping after the glyph being drawn…</source>
        <translation>Nach der Glyphe, die gerade gezeichnet wird, wird angehalten…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="409"/>
        <source>Drawing the style of letter %1 of %2…</source>
        <translation>Stil von Buchstabe %1 von %2 wird gezeichnet…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="410"/>
        <source>Writing the file…</source>
        <translation>Die Datei wird geschrieben…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="427"/>
        <source>Export cancelled: “%1” was not written</source>
        <translation>Export abgebrochen: „%1“ wurde nicht geschrieben</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="432"/>
        <source>Cannot write “%1”.</source>
        <translation>„%1“ kann nicht geschrieben werden.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window_files.cpp" line="436"/>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
</context>
<context>
    <name>callipack::app::MessageBar</name>
    <message>
        <location filename="../app/editor/dialogs/message_bar.cpp" line="29"/>
        <source>Close this message</source>
        <translation>Diese Meldung schließen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/message_bar.cpp" line="30"/>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
</context>
<context>
    <name>callipack::app::NodeEditTool</name>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="154"/>
        <source>A closed path keeps at least three nodes</source>
        <translation>Ein geschlossener Pfad behält mindestens drei Knoten</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="298"/>
        <source>The Warped Glyphs layer is locked (Layers dock)</source>
        <translation>Die Ebene Verzerrte Glyphen ist gesperrt (Ebenenfenster)</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="299"/>
        <source>The Subregions layer is locked (Layers dock)</source>
        <translation>Die Ebene Teilbereiche ist gesperrt (Ebenenfenster)</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="300"/>
        <source>The Constraint Curves layer is locked (Layers dock)</source>
        <translation>Die Ebene „Vorgabekurven“ ist gesperrt (Dock „Ebenen“)</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="417"/>
        <source>Snapped to a node of the subregion of ‘%1’ (hold Alt to drag freely)</source>
        <translation>Am Knoten des Teilbereichs von ‚%1‘ eingerastet (Alt gedrückt halten, um frei zu ziehen)</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="584"/>
        <source>A curve needs at least three nodes</source>
        <translation>Eine Kurve braucht mindestens drei Knoten</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="591"/>
        <source>forced cluster</source>
        <translation>erzwungene Gruppe</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="592"/>
        <source>exclusion</source>
        <translation>Ausschluss</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="593"/>
        <source>word region</source>
        <translation>Wortbereich</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="595"/>
        <source>Insert node in %1</source>
        <translation>Knoten einfügen (%1)</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="597"/>
        <source>Delete node of %1</source>
        <translation>Knoten löschen (%1)</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="600"/>
        <source>This thin part&apos;s exclusion is yours now: Auto Place keeps it; subdivide again to see the change</source>
        <translation>Der Ausschluss dieses dünnen Teils gehört jetzt Ihnen: „Automatisch platzieren“ behält ihn; unterteilen Sie erneut, um die Änderung zu sehen</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="601"/>
        <source>Subdivide again to see the change</source>
        <translation>Unterteilen Sie erneut, um die Änderung zu sehen</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="608"/>
        <source>Insert node in glyph ‘%1’</source>
        <translation>Knoten in Glyphe ‚%1‘ einfügen</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="609"/>
        <source>Delete node of glyph ‘%1’</source>
        <translation>Knoten von Glyphe ‚%1‘ löschen</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="610"/>
        <source>Make node of glyph ‘%1’ smooth</source>
        <translation>Knoten von Glyphe ‚%1‘ glätten</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="611"/>
        <source>Make node of glyph ‘%1’ a corner</source>
        <translation>Knoten von Glyphe ‚%1‘ zur Ecke machen</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="612"/>
        <source>Edit glyph ‘%1’</source>
        <translation>Glyphe ‚%1‘ bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="621"/>
        <source>Insert node in subregion of ‘%1’</source>
        <translation>Knoten in Teilbereich von ‚%1‘ einfügen</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="622"/>
        <source>Delete node of subregion of ‘%1’</source>
        <translation>Knoten von Teilbereich von ‚%1‘ löschen</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="623"/>
        <source>Make node of subregion of ‘%1’ smooth</source>
        <translation>Knoten von Teilbereich von ‚%1‘ glätten</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="624"/>
        <source>Make node of subregion of ‘%1’ a corner</source>
        <translation>Knoten von Teilbereich von ‚%1‘ zur Ecke machen</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="625"/>
        <source>Edit subregion of ‘%1’</source>
        <translation>Teilbereich von ‚%1‘ bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="632"/>
        <source>‘%1’ keeps its hand-edited glyph; Warp &amp; Match it to re-match</source>
        <translation>‚%1‘ behält seine von Hand bearbeitete Glyphe; zum Neuzuordnen „Zuordnen“ wählen</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="641"/>
        <source>Re-matched ‘%1’</source>
        <translation>‚%1‘ neu zugeordnet</translation>
    </message>
    <message>
        <location filename="../app/editor/tools/node_edit_tool.cpp" line="643"/>
        <source>‘%1’ was not re-matched: %2</source>
        <translation>‚%1‘ wurde nicht neu zugeordnet: %2</translation>
    </message>
</context>
<context>
    <name>callipack::app::ParameterForm</name>
    <message>
        <location filename="../app/editor/docks/parameter_form.cpp" line="71"/>
        <source>on</source>
        <translation>ein</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/parameter_form.cpp" line="71"/>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/parameter_form.cpp" line="89"/>
        <source>Default: %1</source>
        <translation>Vorgabe: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/parameter_form.cpp" line="90"/>
        <source>%1
Default: %2</source>
        <translation>%1
Vorgabe: %2</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/parameter_form.cpp" line="98"/>
        <source>This plugin has no settings.</source>
        <translation>Dieses Plugin hat keine Einstellungen.</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/parameter_form.cpp" line="216"/>
        <source>Choose %1</source>
        <translation>%1 wählen</translation>
    </message>
</context>
<context>
    <name>callipack::app::PluginsDialog</name>
    <message>
        <location filename="../app/editor/dialogs/plugins_dialog.cpp" line="25"/>
        <source>About Plugins</source>
        <translation>Über Plugins</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/editor/dialogs/plugins_dialog.cpp" line="32"/>
        <source>%n plugin(s) found, %1 loaded.</source>
        <translation>
            <numerusform>%n Plugin gefunden, %1 geladen.</numerusform>
            <numerusform>%n Plugins gefunden, %1 geladen.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/plugins_dialog.cpp" line="36"/>
        <source>Id</source>
        <translation>Kennung</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/plugins_dialog.cpp" line="36"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/plugins_dialog.cpp" line="36"/>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/plugins_dialog.cpp" line="36"/>
        <source>Stage</source>
        <translation>Stufe</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/plugins_dialog.cpp" line="37"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/plugins_dialog.cpp" line="37"/>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/plugins_dialog.cpp" line="37"/>
        <source>Path</source>
        <translation>Pfad</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/plugins_dialog.cpp" line="48"/>
        <source>loaded</source>
        <translation>geladen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/plugins_dialog.cpp" line="48"/>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>callipack::app::PreferencesDialog</name>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="220"/>
        <source>Cases tried for each letter</source>
        <translation>Für jeden Buchstaben versuchte Schreibweisen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="221"/>
        <source>&amp;Lower case</source>
        <translation>&amp;Kleinbuchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="223"/>
        <source>&amp;Upper case</source>
        <translation>&amp;Großbuchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="266"/>
        <source>Try at least one case.</source>
        <translation>Mindestens eine Schreibweise versuchen.</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="322"/>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="323"/>
        <source>New projects</source>
        <translation>Neue Projekte</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="333"/>
        <source>Shape weight &amp;α:</source>
        <translation>Gewicht der &amp;Form α:</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="334"/>
        <source>Orientation weight &amp;β:</source>
        <translation>Gewicht der &amp;Ausrichtung β:</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="335"/>
        <source>Area weight &amp;γ:</source>
        <translation>Gewicht der F&amp;läche γ:</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="337"/>
        <source>Candidate typefaces (§3.4), tried in this order:</source>
        <translation>Kandidaten-Schriftarten (§3.4), in dieser Reihenfolge versucht:</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="339"/>
        <source>Matching cost Δ = α·Δg + β·Δo + γ·Δa:</source>
        <translation>Zuordnungskosten Δ = α·Δg + β·Δo + γ·Δa:</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="342"/>
        <source>Safety</source>
        <translation>Sicherheit</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="346"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="347"/>
        <source>Off</source>
        <translation>Aus</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="349"/>
        <source>How often unsaved work is written to the recovery folder; 0 turns it off</source>
        <translation>Wie oft ungespeicherte Arbeit in den Wiederherstellungsordner geschrieben wird; 0 schaltet das aus</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="352"/>
        <source>Ask</source>
        <translation>Fragen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="353"/>
        <source>Re-fit them to the new subregions</source>
        <translation>In die neuen Teilbereiche einpassen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="354"/>
        <source>Keep them as they are</source>
        <translation>Unverändert behalten</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="356"/>
        <source>What Subdivide does with glyphs you picked in the candidate browser, locked or edited by hand</source>
        <translation>Was Unterteilen mit Glyphen macht, die Sie in der Kandidatenliste gewählt, fixiert oder von Hand bearbeitet haben</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="358"/>
        <source>Auto&amp;save every:</source>
        <translation>Automatisch &amp;sichern alle:</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="359"/>
        <source>Loc&amp;ked glyphs when subdividing again:</source>
        <translation>Fi&amp;xierte Glyphen beim erneuten Unterteilen:</translation>
    </message>
</context>
<context>
    <name>callipack::app::StageSettingsWidget</name>
    <message>
        <location filename="../app/editor/docks/stage_settings_widget.cpp" line="27"/>
        <source>Subdivide</source>
        <translation>Unterteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/stage_settings_widget.cpp" line="28"/>
        <source>Warp</source>
        <translation>Verzerren</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/stage_settings_widget.cpp" line="29"/>
        <source>Match</source>
        <translation>Zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/stage_settings_widget.cpp" line="30"/>
        <source>Style</source>
        <translation>Stil</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/stage_settings_widget.cpp" line="31"/>
        <source>Segment</source>
        <translation>Segmentieren</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/stage_settings_widget.cpp" line="32"/>
        <source>Judge</source>
        <translation>Prüfen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/stage_settings_widget.cpp" line="45"/>
        <source>The stage plugin whose settings the form shows</source>
        <translation>Das Stufen-Plugin, dessen Einstellungen das Formular zeigt</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/stage_settings_widget.cpp" line="50"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/stage_settings_widget.cpp" line="55"/>
        <source>No stage plugin is loaded</source>
        <translation>Kein Stufen-Plugin geladen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/stage_settings_widget.cpp" line="71"/>
        <source>Reset to Defaults</source>
        <translation>Auf Vorgaben zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/stage_settings_widget.cpp" line="73"/>
        <source>Drop this plugin&apos;s settings saved in the project</source>
        <translation>Die im Projekt gespeicherten Einstellungen dieses Plugins verwerfen</translation>
    </message>
</context>
<context>
    <name>callipack::app::StyleWidget</name>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="34"/>
        <source>How the glyphs are drawn: the loaded style plugins</source>
        <translation>Wie die Glyphen gezeichnet werden: die geladenen Stil-Plugins</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="56"/>
        <source>Reset Letter Settings</source>
        <translation>Buchstabeneinstellungen zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="58"/>
        <source>Drop these letters&apos; own values: they follow Stage Settings › Style again</source>
        <translation>Die eigenen Werte dieser Buchstaben verwerfen: Sie folgen wieder Stufeneinstellungen › Stil</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="63"/>
        <source>Clear Guides</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="65"/>
        <source>Remove these letters&apos; guide curves</source>
        <translation>Die Führungskurven dieser Buchstaben entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="139"/>
        <source>%1 letters</source>
        <translation>%1 Buchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="197"/>
        <source>No guide curves (Guide tool, G)</source>
        <translation>Keine Führungskurven (Führung, G)</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="198"/>
        <source>1 guide curve</source>
        <translation>1 Führungskurve</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="198"/>
        <source>%1 guide curves</source>
        <translation>%1 Führungskurven</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="159"/>
        <source>No letters: type a word first.</source>
        <translation>Keine Buchstaben: zuerst ein Wort eingeben.</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="161"/>
        <source>All letters (select letters on the canvas to style only those)</source>
        <translation>Alle Buchstaben (Buchstaben auf der Zeichenfläche auswählen, um nur diese zu gestalten)</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="163"/>
        <source>Selected: %1</source>
        <translation>Ausgewählt: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="182"/>
        <source>The style “%1” is not loaded; the letters draw as plain ink.</source>
        <translation>Der Stil „%1“ ist nicht geladen; die Buchstaben werden als einfache Tinte gezeichnet.</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="246"/>
        <source>Draw %1 with %2</source>
        <translation>%1 mit %2 zeichnen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="275"/>
        <source>Set %1 of %2</source>
        <translation>%1 von %2 setzen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="287"/>
        <source>Reset style settings of %1</source>
        <translation>Stileinstellungen von %1 zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/style_widget.cpp" line="299"/>
        <source>Clear guide curves of %1</source>
        <translation>Führungskurven von %1 entfernen</translation>
    </message>
</context>
<context>
    <name>callipack::app::TransformWidget</name>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="51"/>
        <location filename="../app/editor/docks/transform_widget.cpp" line="52"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="53"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="58"/>
        <source>Where the letter&apos;s seed is, across the container, in pixels</source>
        <translation>Wo der Startpunkt des Buchstabens liegt, waagrecht im Container, in Pixeln</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="59"/>
        <source>Where the letter&apos;s seed is, down the container, in pixels</source>
        <translation>Wo der Startpunkt des Buchstabens liegt, senkrecht im Container, in Pixeln</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="60"/>
        <source>The letter&apos;s turn, in degrees clockwise (the arrows step by 15°)</source>
        <translation>Die Drehung des Buchstabens in Grad im Uhrzeigersinn (die Pfeile gehen in 15°-Schritten)</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="61"/>
        <source>The letter&apos;s size, 1 being the size Auto Place or Subdivide gave it</source>
        <translation>Die Größe des Buchstabens; 1 ist die Größe, die Automatisch platzieren oder Unterteilen ihm gab</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="72"/>
        <source>&amp;X:</source>
        <translation>&amp;X:</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="73"/>
        <source>&amp;Y:</source>
        <translation>&amp;Y:</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="74"/>
        <source>A&amp;ngle:</source>
        <translation>&amp;Winkel:</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="75"/>
        <source>Sc&amp;ale:</source>
        <translation>&amp;Skalierung:</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="142"/>
        <source>Select a letter on the canvas to place it by numbers.</source>
        <translation>Einen Buchstaben auf der Zeichenfläche auswählen, um ihn mit Zahlen zu platzieren.</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="155"/>
        <source>Letter ‘%1’</source>
        <translation>Buchstabe ‚%1‘</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="156"/>
        <source>%1 letters: X and Y move them together; angle and scale set each</source>
        <translation>%1 Buchstaben: X und Y verschieben sie gemeinsam; Winkel und Skalierung gelten für jeden</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="177"/>
        <source>(%1, %2) is outside the container: the letter went to the nearest point inside, (%3, %4).</source>
        <translation>(%1, %2) liegt außerhalb des Containers: Der Buchstabe steht jetzt am nächsten Punkt darin, (%3, %4).</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="187"/>
        <source>That would move ‘%1’ outside the container: nothing moved.</source>
        <translation>Damit läge „%1“ außerhalb des Containers: Nichts wurde verschoben.</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="243"/>
        <source>Turn %1 letters</source>
        <translation>%1 Buchstaben drehen</translation>
    </message>
    <message>
        <location filename="../app/editor/docks/transform_widget.cpp" line="253"/>
        <source>Scale %1 letters</source>
        <translation>%1 Buchstaben skalieren</translation>
    </message>
</context>
<context>
    <name>callipack::app::TypefaceListEditor</name>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="69"/>
        <source>Tried in this order; drag to reorder</source>
        <translation>In dieser Reihenfolge versucht; zum Umordnen ziehen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="70"/>
        <source>&amp;Add…</source>
        <translation>&amp;Hinzufügen…</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="72"/>
        <source>&amp;Remove</source>
        <translation>&amp;Entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="74"/>
        <source>Move U&amp;p</source>
        <translation>Nach &amp;oben</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="75"/>
        <source>Move Do&amp;wn</source>
        <translation>Nach &amp;unten</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="76"/>
        <source>&amp;Paper&apos;s Four</source>
        <translation>&amp;Vier aus dem Artikel</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="78"/>
        <source>URW Bookman, Bitstream Vera Sans, Nimbus Mono PS and DejaVu Serif, bold (§3.4)</source>
        <translation>URW Bookman, Bitstream Vera Sans, Nimbus Mono PS und DejaVu Serif, fett (§3.4)</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="136"/>
        <source>Add at least one typeface.</source>
        <translation>Mindestens eine Schriftart hinzufügen.</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="140"/>
        <source>“%1” cannot be used: %2</source>
        <translation>„%1“ kann nicht verwendet werden: %2</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="165"/>
        <source>Add Typeface</source>
        <translation>Schriftart hinzufügen</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="181"/>
        <source>&amp;Family:</source>
        <translation>&amp;Familie:</translation>
    </message>
    <message>
        <location filename="../app/editor/dialogs/preferences_dialog.cpp" line="182"/>
        <source>&amp;Style:</source>
        <translation>&amp;Schnitt:</translation>
    </message>
</context>
<context>
    <name>callipack::commands</name>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="48"/>
        <source>Open photo</source>
        <translation>Foto öffnen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="59"/>
        <source>Set container</source>
        <translation>Container setzen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="69"/>
        <source>Add foreground stroke</source>
        <translation>Pinselstrich auf dem Objekt hinzufügen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="70"/>
        <source>Add background stroke</source>
        <translation>Pinselstrich auf dem Hintergrund hinzufügen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="87"/>
        <source>Remove stroke</source>
        <translation>Pinselstrich entfernen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="108"/>
        <source>Change blur and threshold</source>
        <translation>Weichzeichnung und Schwellenwert ändern</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="129"/>
        <source>Set text to “%1”</source>
        <translation>Text auf „%1“ setzen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="145"/>
        <source>Change the case policy</source>
        <translation>Schreibweisenregel ändern</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="161"/>
        <source>Set the text in columns</source>
        <translation>Text in Spalten setzen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="161"/>
        <source>Set the text in rows</source>
        <translation>Text in Zeilen setzen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="186"/>
        <source>Move letter ‘%1’</source>
        <translation>Buchstabe ‚%1‘ bewegen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="220"/>
        <source>Nudge letter ‘%1’</source>
        <translation>Buchstabe ‚%1‘ verrücken</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="221"/>
        <source>Nudge %1 letters</source>
        <translation>%1 Buchstaben verrücken</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="244"/>
        <source>Rotate letter ‘%1’</source>
        <translation>Buchstabe ‚%1‘ drehen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="262"/>
        <source>Scale letter ‘%1’</source>
        <translation>Buchstabe ‚%1‘ skalieren</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="273"/>
        <source>Add forced cluster</source>
        <translation>Erzwungenen Cluster hinzufügen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="274"/>
        <source>Add exclusion</source>
        <translation>Ausschluss hinzufügen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="275"/>
        <source>Add word region</source>
        <translation>Wortbereich hinzufügen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="293"/>
        <source>Remove forced cluster</source>
        <translation>Erzwungenen Cluster entfernen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="295"/>
        <source>Remove exclusion</source>
        <translation>Ausschluss entfernen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="296"/>
        <source>Remove word region</source>
        <translation>Wortbereich entfernen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="326"/>
        <source>Edit forced cluster</source>
        <translation>Erzwungene Gruppe bearbeiten</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="328"/>
        <source>Edit exclusion</source>
        <translation>Ausschluss bearbeiten</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="329"/>
        <source>Edit word region</source>
        <translation>Wortbereich bearbeiten</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="348"/>
        <source>Edit subregion of ‘%1’</source>
        <translation>Teilbereich von ‚%1‘ bearbeiten</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="370"/>
        <source>Edit glyph of ‘%1’</source>
        <translation>Glyphe von ‚%1‘ bearbeiten</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="386"/>
        <source>Use correspondence %1 for ‘%2’</source>
        <translation>Zuordnung %1 für ‚%2‘ verwenden</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="389"/>
        <source>Use %1 ‘%2’ for ‘%3’</source>
        <translation>%1 ‚%2‘ für ‚%3‘ verwenden</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="410"/>
        <source>Lock glyph of ‘%1’</source>
        <translation>Glyphe von ‚%1‘ fixieren</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="411"/>
        <source>Unlock glyph of ‘%1’</source>
        <translation>Fixierung der Glyphe von ‚%1‘ lösen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="412"/>
        <source>Lock %1 glyphs</source>
        <translation>%1 Glyphen fixieren</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="413"/>
        <source>Unlock %1 glyphs</source>
        <translation>Fixierung von %1 Glyphen lösen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="448"/>
        <source>Style ‘%1’ with %2</source>
        <translation>‚%1‘ mit %2 gestalten</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="467"/>
        <source>Set %1 of ‘%2’</source>
        <translation>%1 von ‚%2‘ setzen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="516"/>
        <source>Add guide curve to ‘%1’</source>
        <translation>Führungskurve zu ‚%1‘ hinzufügen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="536"/>
        <source>Remove guide curve from ‘%1’</source>
        <translation>Führungskurve von ‚%1‘ entfernen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="559"/>
        <source>Change %1 settings</source>
        <translation>Einstellungen von %1 ändern</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="571"/>
        <source>Change candidate typefaces</source>
        <translation>Kandidaten-Schriftarten ändern</translation>
    </message>
</context>
<context>
    <name>callipack::stages::StyleHelpers</name>
    <message>
        <location filename="../core/src/stages/style_helpers.cpp" line="34"/>
        <source>%1: the spacing must be a positive number of pixels, not %2</source>
        <translation>%1: Der Abstand muss eine positive Zahl von Pixeln sein, nicht %2</translation>
    </message>
    <message>
        <location filename="../core/src/stages/style_helpers.cpp" line="307"/>
        <source>hatchLines: a spacing of %1 px would need %2 lines across this glyph, more than %3</source>
        <translation>hatchLines: Ein Abstand von %1 px bräuchte %2 Linien über diese Glyphe, mehr als %3</translation>
    </message>
    <message>
        <location filename="../core/src/stages/style_helpers.cpp" line="332"/>
        <source>samplePointsInside: a spacing of %1 px would put about %2 points in this glyph, more than %3</source>
        <translation>samplePointsInside: Ein Abstand von %1 px würde etwa %2 Punkte in diese Glyphe setzen, mehr als %3</translation>
    </message>
</context>
<context>
    <name>callipack::subdivide::LevelSetSubdivider</name>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="102"/>
        <source>Parameter %1 must be a number, not &quot;%2&quot;.</source>
        <translation>Der Parameter %1 muss eine Zahl sein, nicht „%2“.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="140"/>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="172"/>
        <source>The container is empty.</source>
        <translation>Der Container ist leer.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="143"/>
        <source>There are no letters to divide the container among.</source>
        <translation>Es gibt keine Buchstaben, auf die der Container aufgeteilt werden kann.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="145"/>
        <source>%1 seeds were given for %2 letters; every letter needs exactly one seed.</source>
        <translation>Für %2 Buchstaben wurden %1 Startpunkte angegeben; jeder Buchstabe braucht genau einen Startpunkt.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="150"/>
        <source>At most 65534 letters can be subdivided, not %1.</source>
        <translation>Höchstens 65534 Buchstaben lassen sich unterteilen, nicht %1.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="166"/>
        <source>Preparing the container</source>
        <translation>Container wird vorbereitet</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="176"/>
        <source>The exclusion curves cover the whole container.</source>
        <translation>Die Ausschlusskurven bedecken den ganzen Container.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="179"/>
        <source>The container has room for at most %1 letters of the %2 given (%3 usable pixels; each letter needs about %4).</source>
        <translation>Der Container hat Platz für höchstens %1 der %2 angegebenen Buchstaben (%3 nutzbare Pixel; jeder Buchstabe braucht etwa %4).</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="191"/>
        <source>The container has room for at most %1 letters of the %2 given.</source>
        <translation>Der Container hat Platz für höchstens %1 der %2 angegebenen Buchstaben.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="203"/>
        <source>Letter %1 had no usable scale; it starts at 1 (a documented correction).</source>
        <translation>Buchstabe %1 hatte keine brauchbare Skalierung; er beginnt bei 1 (eine dokumentierte Korrektur).</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="215"/>
        <source>Letter %1&apos;s seed %2 is outside the container or inside an exclusion curve; it was moved to the nearest usable pixel %3 (a documented correction).</source>
        <translation>Der Startpunkt %2 von Buchstabe %1 liegt außerhalb des Containers oder in einer Ausschlusskurve; er wurde zum nächsten nutzbaren Pixel %3 verschoben (eine dokumentierte Korrektur).</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="219"/>
        <source>(not a number)</source>
        <translation>(keine Zahl)</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="270"/>
        <source>Growing clusters</source>
        <translation>Cluster wachsen</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="282"/>
        <source>Relaxation step %1 of at most %2</source>
        <translation>Relaxationsschritt %1 von höchstens %2</translation>
    </message>
    <message numerus="yes">
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="337"/>
        <source>%n container pixel(s) cannot be reached from any letter (a part of the container with no letter in it) and stay unassigned.</source>
        <translation>
            <numerusform>%n Container-Pixel ist von keinem Buchstaben aus erreichbar (ein Teil des Containers ohne Buchstaben) und bleibt unzugeordnet.</numerusform>
            <numerusform>%n Container-Pixel sind von keinem Buchstaben aus erreichbar (ein Teil des Containers ohne Buchstaben) und bleiben unzugeordnet.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="345"/>
        <source>Tracing subregions</source>
        <translation>Teilbereiche werden nachgezeichnet</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="355"/>
        <source>Subdivided</source>
        <translation>Unterteilt</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/editor/main.cpp" line="57"/>
        <source>Calligraphic packing editor.</source>
        <translation>Editor für kalligrafische Packungen.</translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="61"/>
        <source>A project file to open.</source>
        <translation>Eine zu öffnende Projektdatei.</translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="66"/>
        <source>Save a picture of the window to &lt;file&gt; and quit.</source>
        <translation>Ein Bild des Fensters in &lt;file&gt; speichern und beenden.</translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="74"/>
        <source>Trigger these workflow actions in turn (comma-separated).</source>
        <translation>Diese Aktionen des Arbeitsablaufs nacheinander auslösen (durch Kommas getrennt).</translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="81"/>
        <source>Take the screenshot while the last stage runs.</source>
        <translation>Das Bildschirmfoto aufnehmen, während die letzte Stufe läuft.</translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="87"/>
        <source>Recover the newest unsaved work a crash left, without asking.</source>
        <translation>Die neueste nach einem Absturz ungespeicherte Arbeit ohne Rückfrage wiederherstellen.</translation>
    </message>
</context>
</TS>
