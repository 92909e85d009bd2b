<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>LetterItem</name>
    <message>
        <location filename="../app/editor/letter_item.cpp" line="95"/>
        <source>Letter %1 of the word: %2%3</source>
        <translation>Buchstabe %1 des Worts: %2%3</translation>
    </message>
</context>
<context>
    <name>LevelSetGrowth</name>
    <message>
        <location filename="../plugins/subdivide-levelset/level_set_growth.cpp" line="312"/>
        <source>Letters %1 and %2 start inside the same forced-cluster area; it goes to letter %1, which has the most of its outline inside, and the others grow from outside it (a documented correction).</source>
        <translation>Die Buchstaben %1 und %2 beginnen im selben erzwungenen Cluster; er geht an Buchstabe %1, dessen Umriss am meisten darin liegt, und die anderen wachsen von außerhalb (eine dokumentierte Korrektur).</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/level_set_growth.cpp" line="415"/>
        <source>The forced-cluster curves leave letter %1 no pixel to grow from.</source>
        <translation>Die Kurven der erzwungenen Cluster lassen Buchstabe %1 kein Pixel zum Wachsen.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/level_set_growth.cpp" line="417"/>
        <source>Letter %1 has no free pixel under its outline; its cluster grows from the nearest free pixel to its seed instead (a documented correction).</source>
        <translation>Buchstabe %1 hat kein freies Pixel unter seinem Umriss; sein Cluster wächst stattdessen vom freien Pixel aus, das seinem Startpunkt am nächsten liegt (eine dokumentierte Korrektur).</translation>
    </message>
</context>
<context>
    <name>MoveLetterTool</name>
    <message>
        <location filename="../app/editor/move_letter_tool.cpp" line="45"/>
        <source>Drag to scale the letter</source>
        <translation>Ziehen, um den Buchstaben zu skalieren</translation>
    </message>
    <message>
        <location filename="../app/editor/move_letter_tool.cpp" line="46"/>
        <source>Drag to turn the letter (Shift: 15° steps)</source>
        <translation>Ziehen, um den Buchstaben zu drehen (Umschalt: in 15°-Schritten)</translation>
    </message>
</context>
<context>
    <name>RegionPaths</name>
    <message>
        <location filename="../plugins/subdivide-levelset/region_paths.cpp" line="155"/>
        <source>Letter %1&apos;s subregion is too small to survive smoothing; its unsmoothed region is traced instead.</source>
        <translation>Der Teilbereich von Buchstabe %1 ist zu klein für die Glättung; stattdessen wird sein ungeglätteter Bereich nachgezeichnet.</translation>
    </message>
</context>
<context>
    <name>StageJobs</name>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="23"/>
        <source>Auto place 1 letter</source>
        <translation>1 Buchstaben verteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="23"/>
        <source>Auto place %1 letters</source>
        <translation>%1 Buchstaben verteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="36"/>
        <source>Subdivide (no relaxation)</source>
        <translation>Unterteilen (ohne Relaxation)</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="37"/>
        <source>Subdivide (1 step)</source>
        <translation>Unterteilen (1 Schritt)</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="37"/>
        <source>Subdivide (%1 steps)</source>
        <translation>Unterteilen (%1 Schritte)</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="45"/>
        <source>there is no photo to segment: use File › New from Photo first</source>
        <translation>es gibt kein Foto zum Segmentieren: zuerst Datei › Neu aus Foto wählen</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="50"/>
        <source>draw at least one foreground and one background stroke first</source>
        <translation>zuerst mindestens einen Pinselstrich auf das Objekt und einen auf den Hintergrund malen</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="54"/>
        <source>the segmenter returned no mask of the photo&apos;s size</source>
        <translation>die Segmentierung lieferte keine Maske in der Größe des Fotos</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="58"/>
        <source>the segmentation found no object: add foreground strokes on it</source>
        <translation>die Segmentierung fand kein Objekt: weitere Pinselstriche auf das Objekt malen</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="61"/>
        <source>Segment the photo</source>
        <translation>Foto segmentieren</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="88"/>
        <source>Warp &amp; match 1 letter</source>
        <translation>1 Buchstaben verzerren &amp; zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_jobs.cpp" line="88"/>
        <source>Warp &amp; match %1 letters</source>
        <translation>%1 Buchstaben verzerren &amp; zuordnen</translation>
    </message>
</context>
<context>
    <name>callipack::app::CandidatesDialog</name>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="374"/>
        <source>Typefaces &amp; Cases</source>
        <translation>Schriftarten &amp; Schreibweisen</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="386"/>
        <source>This project&apos;s candidate typefaces (§3.4), tried in this order. Warp &amp; Match again to use them.</source>
        <translation>Die Kandidaten-Schriftarten dieses Projekts (§3.4), in dieser Reihenfolge versucht. Erneut zuordnen, um sie zu verwenden.</translation>
    </message>
</context>
<context>
    <name>callipack::app::CanvasScene</name>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="298"/>
        <source>Forced cluster: the first letter to reach it takes all of it</source>
        <translation>Erzwungener Cluster: Der erste Buchstabe, der ihn erreicht, bekommt ihn ganz</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="299"/>
        <source>Exclusion: no letter goes here</source>
        <translation>Ausschluss: Hier liegt kein Buchstabe</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="352"/>
        <source>Drawn as plain ink: %1</source>
        <translation>Als einfache Tinte gezeichnet: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="416"/>
        <source>&amp;Photo</source>
        <translation>&amp;Foto</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="417"/>
        <source>&amp;Container</source>
        <translation>&amp;Container</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="418"/>
        <source>S&amp;trokes</source>
        <translation>&amp;Pinselstriche</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="419"/>
        <source>C&amp;onstraint Curves</source>
        <translation>&amp;Vorgabekurven</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="420"/>
        <source>&amp;Subregions</source>
        <translation>&amp;Teilbereiche</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="421"/>
        <source>&amp;Warped Glyphs</source>
        <translation>Verzerrte &amp;Glyphen</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="422"/>
        <source>&amp;Guide Curves</source>
        <translation>Füh&amp;rungskurven</translation>
    </message>
    <message>
        <location filename="../app/editor/canvas_scene.cpp" line="423"/>
        <source>&amp;Letters</source>
        <translation>&amp;Buchstaben</translation>
    </message>
</context>
<context>
    <name>callipack::app::CurveTool</name>
    <message>
        <location filename="../app/editor/curve_tool.cpp" line="94"/>
        <source>The %1 layer is hidden or locked (Layers dock)</source>
        <translation>Die Ebene „%1“ ist ausgeblendet oder gesperrt (Ebenen-Dock)</translation>
    </message>
    <message>
        <location filename="../app/editor/curve_tool.cpp" line="107"/>
        <source>Constraint curves need a container: segment the photo or open a container image first.</source>
        <translation>Vorgabekurven brauchen einen Container: Segmentieren Sie zuerst das Foto oder öffnen Sie ein Container-Bild.</translation>
    </message>
    <message>
        <location filename="../app/editor/curve_tool.cpp" line="114"/>
        <source>Start a guide curve on a glyph: it steers that glyph&apos;s strokes.</source>
        <translation>Beginnen Sie eine Führungskurve auf einer Glyphe: Sie lenkt deren Striche.</translation>
    </message>
    <message>
        <location filename="../app/editor/curve_tool.cpp" line="170"/>
        <source>Draw round the area: the lasso closes itself where you let go.</source>
        <translation>Umfahren Sie den Bereich: Das Lasso schließt sich, wo Sie loslassen.</translation>
    </message>
    <message>
        <location filename="../app/editor/curve_tool.cpp" line="182"/>
        <source>Drag along the direction the strokes should follow.</source>
        <translation>Ziehen Sie in der Richtung, der die Striche folgen sollen.</translation>
    </message>
</context>
<context>
    <name>callipack::app::ExportDialog</name>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="23"/>
        <source>Export Options</source>
        <translation>Exportoptionen</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="25"/>
        <source>Export to &lt;b&gt;%1&lt;/b&gt; (%2)</source>
        <translation>Export nach &lt;b&gt;%1&lt;/b&gt; (%2)</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="30"/>
        <source>Layers</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="31"/>
        <source>&amp;Container</source>
        <translation>&amp;Container</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="33"/>
        <source>&amp;Subregions</source>
        <translation>&amp;Teilbereiche</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="35"/>
        <source>&amp;Glyphs</source>
        <translation>&amp;Glyphen</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="42"/>
        <source>&amp;Transparent background</source>
        <translation>Transparenter &amp;Hintergrund</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="44"/>
        <source>No white page behind the drawing</source>
        <translation>Keine weiße Seite hinter der Zeichnung</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="51"/>
        <source> ×</source>
        <translation> ×</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="52"/>
        <source>Output pixels per container pixel</source>
        <translation>Ausgabepixel je Container-Pixel</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="60"/>
        <source>&amp;Scale (PNG):</source>
        <translation>&amp;Skalierung (PNG):</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="64"/>
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <location filename="../app/editor/export_dialog.cpp" line="119"/>
        <source>%1 × %2 pixels</source>
        <translation>%1 × %2 Pixel</translation>
    </message>
</context>
<context>
    <name>callipack::app::LayersWidget</name>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="32"/>
        <source>Layer</source>
        <translation>Ebene</translation>
    </message>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="32"/>
        <source>Lock</source>
        <translation>Sperre</translation>
    </message>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="36"/>
        <source>Tick to show a layer; lock it to keep the canvas tools off it</source>
        <translation>Ankreuzen, um eine Ebene zu zeigen; sperren, damit die Werkzeuge sie nicht ändern</translation>
    </message>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="44"/>
        <source>Nothing on the canvas edits this layer</source>
        <translation>Kein Werkzeug auf der Zeichenfläche bearbeitet diese Ebene</translation>
    </message>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="72"/>
        <source>Locked: the canvas tools leave it alone</source>
        <translation>Gesperrt: Die Werkzeuge lassen sie unverändert</translation>
    </message>
    <message>
        <location filename="../app/editor/layers_widget.cpp" line="72"/>
        <source>Unlocked</source>
        <translation>Entsperrt</translation>
    </message>
</context>
<context>
    <name>callipack::app::LettersWidget</name>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Letter</source>
        <translation>Buchstabe</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Typeface</source>
        <translation>Schriftart</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Glyph</source>
        <translation>Glyphe</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Shift</source>
        <translation>Versatz</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Δg</source>
        <translation>Δg</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Δo</source>
        <translation>Δo</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="56"/>
        <source>Δa</source>
        <translation>Δa</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="57"/>
        <source>Δ</source>
        <translation>Δ</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="58"/>
        <source>Shape: mean χ² distance of shape contexts (§3.4)</source>
        <translation>Form: mittlere χ²-Distanz der Shape Contexts (§3.4)</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="59"/>
        <source>Orientation: |θ|/π of the rigid fit</source>
        <translation>Ausrichtung: |θ|/π der starren Anpassung</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="60"/>
        <source>Area: 1 − A_w/A_r</source>
        <translation>Fläche: 1 − A_w/A_r</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="61"/>
        <source>Total cost αΔg + βΔo + γΔa</source>
        <translation>Gesamtkosten αΔg + βΔo + γΔa</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="76"/>
        <source>Double-click a candidate (or press Enter) to draw it instead</source>
        <translation>Einen Kandidaten doppelklicken (oder Eingabe drücken), um ihn stattdessen zu zeichnen</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="138"/>
        <source>not matched</source>
        <translation>nicht zugeordnet</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="143"/>
        <source>Imported shape</source>
        <translation>Importierte Form</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="145"/>
        <source>shape</source>
        <translation>Form</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="146"/>
        <source> (edited)</source>
        <translation> (bearbeitet)</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="186"/>
        <source>Warp and match (step 4) to see this letter&apos;s candidates.</source>
        <translation>Zuordnen (Schritt 4) ausführen, um die Kandidaten dieses Buchstabens zu sehen.</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="192"/>
        <source>An imported shape has one candidate, itself:</source>
        <translation>Eine importierte Form hat einen Kandidaten, sich selbst:</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="193"/>
        <source>Candidates for ‘%1’, cheapest first:</source>
        <translation>Kandidaten für ‚%1‘, günstigste zuerst:</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="198"/>
        <source>Shape</source>
        <translation>Form</translation>
    </message>
    <message>
        <location filename="../app/editor/letters_widget.cpp" line="201"/>
        <source>%1 ‘%2’, shift %3
Δg %4  Δo %5  Δa %6  Δ %7</source>
        <translation>%1 ‚%2‘, Versatz %3
Δg %4  Δo %5  Δa %6  Δ %7</translation>
    </message>
</context>
<context>
    <name>callipack::app::MainWindow</name>
    <message>
        <location filename="../app/editor/main_window.cpp" line="99"/>
        <source>SVG (*.svg)</source>
        <translation>SVG (*.svg)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="99"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="100"/>
        <source>PostScript (*.ps)</source>
        <translation>PostScript (*.ps)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="101"/>
        <source>Encapsulated PostScript (*.eps)</source>
        <translation>Encapsulated PostScript (*.eps)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="102"/>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="107"/>
        <source>Callipack projects (*.callipack)</source>
        <translation>Callipack-Projekte (*.callipack)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="108"/>
        <source>All files (*)</source>
        <translation>Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="258"/>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="260"/>
        <source>Start a new project</source>
        <translation>Ein neues Projekt beginnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="264"/>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="266"/>
        <source>Open a project file</source>
        <translation>Eine Projektdatei öffnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="270"/>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="272"/>
        <source>Save the project</source>
        <translation>Das Projekt speichern</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="276"/>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="278"/>
        <source>Save the project under a new name</source>
        <translation>Das Projekt unter einem neuen Namen speichern</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="282"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="285"/>
        <source>Quit Callipack</source>
        <translation>Callipack beenden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="289"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="292"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="296"/>
        <source>Zoom &amp;In</source>
        <translation>Ver&amp;größern</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="299"/>
        <source>Zoom &amp;Out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="304"/>
        <source>&amp;Fit to Window</source>
        <translation>An Fenster &amp;anpassen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="308"/>
        <source>&amp;Actual Size (100%)</source>
        <translation>&amp;Originalgröße (100 %)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="326"/>
        <source>&amp;About Callipack</source>
        <translation>Über &amp;Callipack</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="343"/>
        <source>Export the drawing as SVG, PDF, PostScript, EPS or PNG</source>
        <translation>Die Zeichnung als SVG, PDF, PostScript, EPS oder PNG exportieren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="344"/>
        <source>Export the drawing (Ctrl+E)</source>
        <translation>Die Zeichnung exportieren (Strg+E)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="347"/>
        <source>Auto &amp;Place</source>
        <translation>&amp;Verteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="348"/>
        <source>Spread the letters over the container in reading order</source>
        <translation>Die Buchstaben in Leserichtung über den Container verteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="350"/>
        <source>S&amp;tep</source>
        <translation>&amp;Schritt</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="351"/>
        <source>Subdivide the container with one relaxation step</source>
        <translation>Den Container mit einem Relaxationsschritt unterteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="352"/>
        <source>Subdivide with one relaxation step (F6)</source>
        <translation>Mit einem Relaxationsschritt unterteilen (F6)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="354"/>
        <source>&amp;Run</source>
        <translation>Aus&amp;führen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="355"/>
        <source>Subdivide, relaxing until the letters settle</source>
        <translation>Unterteilen und relaxieren, bis die Buchstaben zur Ruhe kommen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="356"/>
        <source>Subdivide, relaxing until the letters settle (Shift+F6)</source>
        <translation>Unterteilen und relaxieren, bis die Buchstaben ruhen (Umschalt+F6)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="358"/>
        <source>&amp;Warp &amp;&amp; Match</source>
        <translation>&amp;Zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="359"/>
        <source>Warp and match the selected letters, or all when none is selected</source>
        <translation>Die ausgewählten Buchstaben verzerren und zuordnen, oder alle, wenn keiner ausgewählt ist</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="360"/>
        <source>Warp and match the selected letters, or all (F7)</source>
        <translation>Die ausgewählten oder alle Buchstaben verzerren und zuordnen (F7)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="363"/>
        <source>Edit &amp;Nodes</source>
        <translation>&amp;Knoten bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="367"/>
        <source>Edit the nodes of subregions and glyphs (N)</source>
        <translation>Die Knoten von Teilbereichen und Glyphen bearbeiten (N)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="368"/>
        <source>&amp;Move Letters</source>
        <translation>Buchstaben &amp;bewegen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="369"/>
        <source>Drag letters to move them; Ctrl+wheel scales, Ctrl+Shift+wheel turns</source>
        <translation>Buchstaben ziehen, um sie zu bewegen; Strg+Mausrad skaliert, Strg+Umschalt+Mausrad dreht</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="370"/>
        <source>Move, scale and turn letters (V)</source>
        <translation>Buchstaben bewegen, skalieren und drehen (V)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="371"/>
        <source>&amp;Object Brush</source>
        <translation>&amp;Objektpinsel</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="372"/>
        <source>Paint over the object to extract (red strokes)</source>
        <translation>Über das freizustellende Objekt malen (rote Pinselstriche)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="373"/>
        <source>Mark the object on the photo (F)</source>
        <translation>Das Objekt auf dem Foto markieren (F)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="374"/>
        <source>&amp;Background Brush</source>
        <translation>&amp;Hintergrundpinsel</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="375"/>
        <source>Paint over the background around the object (blue strokes)</source>
        <translation>Über den Hintergrund um das Objekt malen (blaue Pinselstriche)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="376"/>
        <source>Mark the background on the photo (B)</source>
        <translation>Den Hintergrund auf dem Foto markieren (B)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="377"/>
        <source>&amp;Cluster Lasso</source>
        <translation>&amp;Cluster-Lasso</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="378"/>
        <source>Draw round an area one letter must take whole (§3.2, forced cluster)</source>
        <translation>Einen Bereich umranden, den ein Buchstabe ganz erhalten muss (§3.2, erzwungener Cluster)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="379"/>
        <source>Force an area into one letter&apos;s subregion (C)</source>
        <translation>Einen Bereich dem Teilbereich eines Buchstabens zuweisen (C)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="380"/>
        <source>E&amp;xclusion Lasso</source>
        <translation>&amp;Ausschluss-Lasso</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="381"/>
        <source>Draw round an area no letter may enter; it is drawn solid (§3.2)</source>
        <translation>Einen Bereich umranden, den kein Buchstabe betreten darf; er wird gefüllt gezeichnet (§3.2)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="382"/>
        <source>Keep letters out of an area (X)</source>
        <translation>Buchstaben aus einem Bereich fernhalten (X)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="383"/>
        <source>&amp;Guide Curve</source>
        <translation>&amp;Führungskurve</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="384"/>
        <source>Drag across a glyph along the direction its strokes should follow (§4)</source>
        <translation>Über eine Glyphe in der Richtung ziehen, der ihre Striche folgen sollen (§4)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="385"/>
        <source>Steer the strokes of a glyph&apos;s style (G)</source>
        <translation>Die Striche des Glyphenstils lenken (G)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="386"/>
        <source>Clear Constraint C&amp;urves</source>
        <translation>Vorgabekurven &amp;entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="387"/>
        <source>Remove every forced-cluster and exclusion curve</source>
        <translation>Alle Kurven für erzwungene Cluster und Ausschlüsse entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="342"/>
        <source>&amp;Export…</source>
        <translation>&amp;Export…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="122"/>
        <source>Re-match Hand-Edited Glyphs?</source>
        <translation>Von Hand bearbeitete Glyphen neu zuordnen?</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="123"/>
        <source>You edited the glyphs of %1 by hand. Warp and match them again, replacing your edits?</source>
        <translation>Sie haben die Glyphen von %1 von Hand bearbeitet. Erneut verzerren und zuordnen und Ihre Änderungen ersetzen?</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="126"/>
        <source>Re-match All</source>
        <translation>Alle neu zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="127"/>
        <source>Keep My Edits</source>
        <translation>Änderungen behalten</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="134"/>
        <source>Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="135"/>
        <source>The document “%1” has unsaved changes.</source>
        <translation>Das Dokument „%1“ hat ungespeicherte Änderungen.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="137"/>
        <source>Do you want to save your changes?</source>
        <translation>Möchten Sie die Änderungen speichern?</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="364"/>
        <source>Click a glyph or a subregion, then drag its nodes; double-click its outline to add a node, Delete removes one, S makes it smooth or a corner; editing a subregion re-matches its letter</source>
        <translation>Eine Glyphe oder einen Teilbereich anklicken und seine Knoten ziehen; Doppelklick auf den Umriss fügt einen Knoten ein, Entf löscht einen, S macht ihn glatt oder zur Ecke; ein bearbeiteter Teilbereich ordnet seinen Buchstaben neu zu</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="393"/>
        <source>Clear 1 constraint curve</source>
        <translation>1 Vorgabekurve entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="394"/>
        <source>Clear %1 constraint curves</source>
        <translation>%1 Vorgabekurven entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="400"/>
        <source>Move</source>
        <translation>Bewegen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="401"/>
        <source>Cluster</source>
        <translation>Cluster</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="402"/>
        <source>Exclude</source>
        <translation>Ausschluss</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="403"/>
        <source>Nodes</source>
        <translation>Knoten</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="404"/>
        <source>Guide</source>
        <translation>Führung</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="430"/>
        <source>&amp;Segment</source>
        <translation>&amp;Segmentieren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="431"/>
        <source>Extract the object the strokes mark from the photo (§3.1)</source>
        <translation>Das mit den Pinselstrichen markierte Objekt aus dem Foto freistellen (§3.1)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="432"/>
        <source>Segment the photo with the chosen method (F5)</source>
        <translation>Das Foto mit der gewählten Methode segmentieren (F5)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="434"/>
        <source>Re&amp;vert</source>
        <translation>Neu &amp;laden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="435"/>
        <source>Reload the saved file, dropping the unsaved changes</source>
        <translation>Die gespeicherte Datei neu laden und die ungespeicherten Änderungen verwerfen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="440"/>
        <source>Revert</source>
        <translation>Neu laden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="441"/>
        <source>Drop the unsaved changes and reload “%1”?</source>
        <translation>Die ungespeicherten Änderungen verwerfen und „%1“ neu laden?</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="447"/>
        <source>New from &amp;Photo…</source>
        <translation>Neu aus F&amp;oto…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="448"/>
        <source>Start a project from a photo to segment</source>
        <translation>Ein Projekt aus einem zu segmentierenden Foto beginnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="450"/>
        <source>New from Photo</source>
        <translation>Neu aus Foto</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="451"/>
        <location filename="../app/editor/main_window.cpp" line="459"/>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.webp)</source>
        <translation>Bilder (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.webp)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="455"/>
        <source>New from &amp;Container Image…</source>
        <translation>Neu aus &amp;Container-Bild…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="456"/>
        <source>Start a project from a silhouette (dark or opaque inside)</source>
        <translation>Ein Projekt aus einer Silhouette beginnen (innen dunkel oder deckend)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="458"/>
        <source>New from Container Image</source>
        <translation>Neu aus Container-Bild</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="464"/>
        <source>About &amp;Plugins…</source>
        <translation>Über &amp;Plugins…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="467"/>
        <source>Re-run on Setting &amp;Changes</source>
        <translation>Bei &amp;Änderungen neu berechnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="468"/>
        <source>A change in Stage Settings runs again what it makes out of date: the subdivision and the matching, or the matching</source>
        <translation>Eine Änderung der Stufeneinstellungen berechnet neu, was sie veraltet: die Unterteilung und die Zuordnung oder nur die Zuordnung</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="478"/>
        <source>&amp;Import Shape as Letter…</source>
        <translation>Form als Buchstaben &amp;importieren…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="479"/>
        <source>Add an SVG drawing (a symbol, a seal character) to the word as a letter</source>
        <translation>Eine SVG-Zeichnung (ein Symbol, ein Siegelzeichen) als Buchstaben an das Wort anfügen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="481"/>
        <source>Import Shape as Letter</source>
        <translation>Form als Buchstaben importieren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="482"/>
        <source>SVG drawings (*.svg)</source>
        <translation>SVG-Zeichnungen (*.svg)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="487"/>
        <source>Pre&amp;ferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="493"/>
        <source>Typefaces and matching weights for new projects, autosave</source>
        <translation>Schriftarten und Zuordnungsgewichte für neue Projekte, automatische Sicherung</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="495"/>
        <source>&amp;Typefaces &amp;&amp; Cases…</source>
        <translation>Schrif&amp;tarten &amp;&amp; Schreibweisen…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="496"/>
        <source>The typefaces and cases this project&apos;s letters are matched with</source>
        <translation>Die Schriftarten und Schreibweisen, mit denen die Buchstaben dieses Projekts zugeordnet werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="554"/>
        <source>Cannot Use This Typeface</source>
        <translation>Schriftart nicht verwendbar</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="554"/>
        <source>“%1”: %2</source>
        <translation>„%1“: %2</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="575"/>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="579"/>
        <location filename="../app/editor/main_window.cpp" line="797"/>
        <location filename="../app/editor/main_window.cpp" line="906"/>
        <source>&lt;New document&gt;</source>
        <translation>&lt;Neues Dokument&gt;</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="581"/>
        <source>Stage Settings</source>
        <translation>Stufeneinstellungen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="587"/>
        <source>Word &amp; Letters</source>
        <translation>Wort &amp; Buchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="593"/>
        <source>Cannot Use This Candidate</source>
        <translation>Kandidat nicht verwendbar</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="595"/>
        <source>Style</source>
        <translation>Stil</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="611"/>
        <source>Layers</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="631"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="636"/>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="649"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="661"/>
        <source>Main Toolbar</source>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="672"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="674"/>
        <source>&amp;History</source>
        <translation>&amp;Verlauf</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="678"/>
        <source>&amp;Stage Settings</source>
        <translation>&amp;Stufeneinstellungen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="681"/>
        <source>&amp;Word &amp;&amp; Letters</source>
        <translation>&amp;Wort &amp;&amp; Buchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="684"/>
        <source>St&amp;yle</source>
        <translation>S&amp;til</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="687"/>
        <source>Layers &amp;Dock</source>
        <translation>Ebenen&amp;fenster</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="690"/>
        <source>&amp;Toolbar</source>
        <translation>Werkzeug&amp;leiste</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="693"/>
        <source>&amp;Layers</source>
        <translation>&amp;Ebenen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="701"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="724"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="725"/>
        <source>Stop the running stage; the project stays as it was</source>
        <translation>Die laufende Stufe abbrechen; das Projekt bleibt unverändert</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="747"/>
        <location filename="../app/editor/main_window.cpp" line="1059"/>
        <location filename="../app/editor/main_window.cpp" line="1758"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="762"/>
        <source>%1%</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="767"/>
        <source>x %1, y %2</source>
        <translation>x %1, y %2</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="800"/>
        <source>New project</source>
        <translation>Neues Projekt</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="808"/>
        <source>Open Project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="824"/>
        <source>Cannot Open Project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="825"/>
        <location filename="../app/editor/main_window.cpp" line="952"/>
        <source>Cannot open “%1”.</source>
        <translation>„%1“ kann nicht geöffnet werden.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="832"/>
        <location filename="../app/editor/main_window.cpp" line="902"/>
        <location filename="../app/editor/main_window.cpp" line="955"/>
        <source>&lt;Opened %1&gt;</source>
        <translation>&lt;%1 geöffnet&gt;</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="835"/>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="863"/>
        <source>Autosave failed: %1</source>
        <translation>Automatische Sicherung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="897"/>
        <source>Cannot Recover</source>
        <translation>Wiederherstellung nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="908"/>
        <source>Recover unsaved changes</source>
        <translation>Ungespeicherte Änderungen wiederherstellen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="914"/>
        <source>Recovered unsaved changes</source>
        <translation>Ungespeicherte Änderungen wiederhergestellt</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="923"/>
        <source>Callipack did not close normally. Unsaved changes to %1 from %2 were kept.</source>
        <translation>Callipack wurde nicht normal beendet. Ungespeicherte Änderungen an %1 vom %2 wurden aufbewahrt.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="924"/>
        <source>an untitled project</source>
        <translation>einem unbenannten Projekt</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="928"/>
        <source>Recover Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen wiederherstellen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="928"/>
        <source>Recover them?</source>
        <translation>Sollen sie wiederhergestellt werden?</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="952"/>
        <source>Cannot Revert</source>
        <translation>Neu laden nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="957"/>
        <source>Reverted to %1</source>
        <translation>Auf %1 zurückgesetzt</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="996"/>
        <source>&amp;Clear Menu</source>
        <translation>Menü &amp;leeren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1036"/>
        <location filename="../app/editor/main_window.cpp" line="1621"/>
        <source>Cannot Open Image</source>
        <translation>Bild kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1061"/>
        <source>Save Project As</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1077"/>
        <source>Cannot Save Project</source>
        <translation>Projekt kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1078"/>
        <source>Cannot save “%1”.</source>
        <translation>„%1“ kann nicht gespeichert werden.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1085"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1125"/>
        <source>About Callipack</source>
        <translation>Über Callipack</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1126"/>
        <source>&lt;h3&gt;Callipack %1&lt;/h3&gt;&lt;p&gt;An editor for calligraphic packings: the letters of a word, warped so that together they fill a shape.&lt;/p&gt;&lt;p&gt;After J. Xu and C. S. Kaplan, “Calligraphic Packing”, &lt;i&gt;Graphics Interface 2007&lt;/i&gt;.&lt;/p&gt;&lt;p&gt;Licensed under the GNU General Public License, version 3 or later.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Callipack %1&lt;/h3&gt;&lt;p&gt;Ein Editor für kalligrafische Packungen: die Buchstaben eines Worts, so verzerrt, dass sie zusammen eine Form füllen.&lt;/p&gt;&lt;p&gt;Nach J. Xu und C. S. Kaplan, „Calligraphic Packing“, &lt;i&gt;Graphics Interface 2007&lt;/i&gt;.&lt;/p&gt;&lt;p&gt;Lizenziert unter der GNU General Public License, Version 3 oder später.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1163"/>
        <source>Container</source>
        <translation>Container</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1168"/>
        <source>Workflow</source>
        <translation>Arbeitsablauf</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1180"/>
        <source>1 Container</source>
        <translation>1 Container</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1187"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1188"/>
        <source>Brush size, in photo pixels</source>
        <translation>Pinselgröße in Fotopixeln</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1194"/>
        <source>The segmentation method</source>
        <translation>Die Segmentierungsmethode</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1204"/>
        <source>σ </source>
        <translation>σ </translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1205"/>
        <source>Blur of the object mask before the threshold (§3.1), pixels</source>
        <translation>Weichzeichnung der Objektmaske vor dem Schwellenwert (§3.1), in Pixeln</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1209"/>
        <source>threshold </source>
        <translation>Schwelle </translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1210"/>
        <source>Lower grows the container, higher shrinks it (128 keeps the mask&apos;s edge)</source>
        <translation>Niedriger vergrößert den Container, höher verkleinert ihn (128 behält den Rand der Maske)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1222"/>
        <source>That would leave the container empty</source>
        <translation>Damit bliebe der Container leer</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1237"/>
        <source>2 Letters</source>
        <translation>2 Wort</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1241"/>
        <source>Word</source>
        <translation>Wort</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1242"/>
        <source>The word to pack; Enter sets it</source>
        <translation>Das zu packende Wort; Eingabe übernimmt es</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1252"/>
        <source>3 Subdivide</source>
        <translation>3 Unterteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1258"/>
        <source>4 Warp &amp; match</source>
        <translation>4 Verzerren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1262"/>
        <source>5 Style</source>
        <translation>5 Stil</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1265"/>
        <source>6 Export</source>
        <translation>6 Export</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1268"/>
        <source>&amp;Stages</source>
        <translation>&amp;Stufen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1315"/>
        <source>no plugin &apos;%1&apos; is loaded</source>
        <translation>kein Plugin „%1“ geladen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1322"/>
        <source>The settings of %1 are not valid: %2</source>
        <translation>Die Einstellungen von %1 sind ungültig: %2</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1344"/>
        <source>Type a word to pack.</source>
        <translation>Ein zu packendes Wort eingeben.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1346"/>
        <source>The text must be one word, without spaces.</source>
        <translation>Der Text muss ein einzelnes Wort ohne Leerzeichen sein.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1356"/>
        <source>The character U+FFFC stands for an imported shape; add shapes with File › Import Shape as Letter.</source>
        <translation>Das Zeichen U+FFFC steht für eine importierte Form; Formen fügen Sie mit Datei › Form als Buchstaben importieren hinzu.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1370"/>
        <source>Cannot Set the Word</source>
        <translation>Wort kann nicht gesetzt werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1375"/>
        <source>Now place the letters: drag them, or Auto Place</source>
        <translation>Jetzt die Buchstaben platzieren: ziehen oder verteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1384"/>
        <source>The project has no container yet.</source>
        <translation>Das Projekt hat noch keinen Container.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1386"/>
        <source>Type a word first.</source>
        <translation>Zuerst ein Wort eingeben.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1400"/>
        <source>Cannot Place the Letters</source>
        <translation>Buchstaben können nicht platziert werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1420"/>
        <location filename="../app/editor/main_window.cpp" line="1428"/>
        <source>Cannot Subdivide</source>
        <translation>Unterteilen nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1442"/>
        <location filename="../app/editor/main_window.cpp" line="1576"/>
        <location filename="../app/editor/main_window.cpp" line="1580"/>
        <source>Cannot Warp and Match</source>
        <translation>Verzerren und Zuordnen nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1446"/>
        <source>The container is not subdivided yet: run step 3 first.</source>
        <translation>Der Container ist noch nicht unterteilt: zuerst Schritt 3 ausführen.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1476"/>
        <source>Nothing to match: every chosen glyph was edited by hand</source>
        <translation>Nichts zuzuordnen: Jede gewählte Glyphe wurde von Hand bearbeitet</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1494"/>
        <source>Cannot Import the Shape</source>
        <translation>Die Form kann nicht importiert werden</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1508"/>
        <source>Import shape ‘%1’</source>
        <translation>Form ‚%1‘ importieren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1511"/>
        <source>Imported “%1” as the word&apos;s last letter: place it, then subdivide</source>
        <translation>„%1“ als letzten Buchstaben des Worts importiert: platzieren Sie ihn, dann unterteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1591"/>
        <source>Cannot Segment</source>
        <translation>Segmentieren nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1595"/>
        <source>The Container layer is locked (Layers dock)</source>
        <translation>Die Ebene Container ist gesperrt (Ebenenfenster)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1601"/>
        <source>No segmentation plugin is loaded (see Help › About Plugins).</source>
        <translation>Kein Segmentierungs-Plugin geladen (siehe Hilfe › Über Plugins).</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1628"/>
        <source>Cannot Use as Container</source>
        <translation>Als Container nicht verwendbar</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1644"/>
        <source>New project from the container %1</source>
        <translation>Neues Projekt aus dem Container %1</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1645"/>
        <source>New project from the photo %1: mark the object (F) and the background (B), then Segment (F5)</source>
        <translation>Neues Projekt aus dem Foto %1: Objekt (F) und Hintergrund (B) markieren, dann segmentieren (F5)</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1694"/>
        <source>Canceling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1701"/>
        <source>Working… %p%</source>
        <translation>Läuft… %p %</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1713"/>
        <source>%p%</source>
        <translation>%p %</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1728"/>
        <source>The project changed while “%1” ran; its result was discarded.</source>
        <translation>Das Projekt hat sich geändert, während „%1“ lief; das Ergebnis wurde verworfen.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1733"/>
        <source>Done: %1</source>
        <translation>Fertig: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1737"/>
        <source>Canceled; the project is unchanged</source>
        <translation>Abgebrochen; das Projekt ist unverändert</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1762"/>
        <source>Export Drawing</source>
        <translation>Zeichnung exportieren</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1782"/>
        <source>Cannot Export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1785"/>
        <source>There is nothing to export yet.</source>
        <translation>Es gibt noch nichts zu exportieren.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1794"/>
        <source>Cannot write “%1”.</source>
        <translation>„%1“ kann nicht geschrieben werden.</translation>
    </message>
    <message>
        <location filename="../app/editor/main_window.cpp" line="1798"/>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
</context>
<context>
    <name>callipack::app::NodeEditTool</name>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="123"/>
        <source>A closed path keeps at least three nodes</source>
        <translation>Ein geschlossener Pfad behält mindestens drei Knoten</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="267"/>
        <source>The Warped Glyphs layer is locked (Layers dock)</source>
        <translation>Die Ebene Verzerrte Glyphen ist gesperrt (Ebenenfenster)</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="268"/>
        <source>The Subregions layer is locked (Layers dock)</source>
        <translation>Die Ebene Teilbereiche ist gesperrt (Ebenenfenster)</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="399"/>
        <source>Insert node in glyph ‘%1’</source>
        <translation>Knoten in Glyphe ‚%1‘ einfügen</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="400"/>
        <source>Delete node of glyph ‘%1’</source>
        <translation>Knoten von Glyphe ‚%1‘ löschen</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="401"/>
        <source>Make node of glyph ‘%1’ smooth</source>
        <translation>Knoten von Glyphe ‚%1‘ glätten</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="402"/>
        <source>Make node of glyph ‘%1’ a corner</source>
        <translation>Knoten von Glyphe ‚%1‘ zur Ecke machen</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="403"/>
        <source>Edit glyph ‘%1’</source>
        <translation>Glyphe ‚%1‘ bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="412"/>
        <source>Insert node in subregion of ‘%1’</source>
        <translation>Knoten in Teilbereich von ‚%1‘ einfügen</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="413"/>
        <source>Delete node of subregion of ‘%1’</source>
        <translation>Knoten von Teilbereich von ‚%1‘ löschen</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="414"/>
        <source>Make node of subregion of ‘%1’ smooth</source>
        <translation>Knoten von Teilbereich von ‚%1‘ glätten</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="415"/>
        <source>Make node of subregion of ‘%1’ a corner</source>
        <translation>Knoten von Teilbereich von ‚%1‘ zur Ecke machen</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="416"/>
        <source>Edit subregion of ‘%1’</source>
        <translation>Teilbereich von ‚%1‘ bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="423"/>
        <source>‘%1’ keeps its hand-edited glyph; Warp &amp; Match it to re-match</source>
        <translation>‚%1‘ behält seine von Hand bearbeitete Glyphe; zum Neuzuordnen „Zuordnen“ wählen</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="432"/>
        <source>Re-matched ‘%1’</source>
        <translation>‚%1‘ neu zugeordnet</translation>
    </message>
    <message>
        <location filename="../app/editor/node_edit_tool.cpp" line="434"/>
        <source>‘%1’ was not re-matched: %2</source>
        <translation>‚%1‘ wurde nicht neu zugeordnet: %2</translation>
    </message>
</context>
<context>
    <name>callipack::app::ParameterForm</name>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="70"/>
        <source>on</source>
        <translation>ein</translation>
    </message>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="70"/>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="88"/>
        <source>Default: %1</source>
        <translation>Vorgabe: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="89"/>
        <source>%1
Default: %2</source>
        <translation>%1
Vorgabe: %2</translation>
    </message>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="97"/>
        <source>This plugin has no settings.</source>
        <translation>Dieses Plugin hat keine Einstellungen.</translation>
    </message>
    <message>
        <location filename="../app/editor/parameter_form.cpp" line="205"/>
        <source>Choose %1</source>
        <translation>%1 wählen</translation>
    </message>
</context>
<context>
    <name>callipack::app::PluginsDialog</name>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="18"/>
        <source>About Plugins</source>
        <translation>Über Plugins</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/editor/plugins_dialog.cpp" line="25"/>
        <source>%n plugin(s) found, %1 loaded.</source>
        <translation>
            <numerusform>%n Plugin gefunden, %1 geladen.</numerusform>
            <numerusform>%n Plugins gefunden, %1 geladen.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="29"/>
        <source>Id</source>
        <translation>Kennung</translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="29"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="29"/>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="29"/>
        <source>Stage</source>
        <translation>Stufe</translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="30"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="30"/>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="30"/>
        <source>Path</source>
        <translation>Pfad</translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="41"/>
        <source>loaded</source>
        <translation>geladen</translation>
    </message>
    <message>
        <location filename="../app/editor/plugins_dialog.cpp" line="41"/>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>callipack::app::PreferencesDialog</name>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="72"/>
        <source>Cases tried for each letter</source>
        <translation>Für jeden Buchstaben versuchte Schreibweisen</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="73"/>
        <source>&amp;Lower case</source>
        <translation>&amp;Kleinbuchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="75"/>
        <source>&amp;Upper case</source>
        <translation>&amp;Großbuchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="91"/>
        <source>Try at least one case.</source>
        <translation>Mindestens eine Schreibweise versuchen.</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="297"/>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="298"/>
        <source>New projects</source>
        <translation>Neue Projekte</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="311"/>
        <source>Shape weight &amp;α:</source>
        <translation>Gewicht der &amp;Form α:</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="312"/>
        <source>Orientation weight &amp;β:</source>
        <translation>Gewicht der &amp;Ausrichtung β:</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="313"/>
        <source>Area weight &amp;γ:</source>
        <translation>Gewicht der F&amp;läche γ:</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="315"/>
        <source>Candidate typefaces (§3.4), tried in this order:</source>
        <translation>Kandidaten-Schriftarten (§3.4), in dieser Reihenfolge versucht:</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="318"/>
        <source>Matching cost Δ = α·Δg + β·Δo + γ·Δa:</source>
        <translation>Zuordnungskosten Δ = α·Δg + β·Δo + γ·Δa:</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="321"/>
        <source>Safety</source>
        <translation>Sicherheit</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="325"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="326"/>
        <source>Off</source>
        <translation>Aus</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="328"/>
        <source>How often unsaved work is written to the recovery folder; 0 turns it off</source>
        <translation>Wie oft ungespeicherte Arbeit in den Wiederherstellungsordner geschrieben wird; 0 schaltet das aus</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="330"/>
        <source>Auto&amp;save every:</source>
        <translation>Automatisch &amp;sichern alle:</translation>
    </message>
</context>
<context>
    <name>callipack::app::StageSettingsWidget</name>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="26"/>
        <source>Subdivide</source>
        <translation>Unterteilen</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="27"/>
        <source>Warp</source>
        <translation>Verzerren</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="28"/>
        <source>Match</source>
        <translation>Zuordnen</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="29"/>
        <source>Style</source>
        <translation>Stil</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="30"/>
        <source>Segment</source>
        <translation>Segmentieren</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="43"/>
        <source>The stage plugin whose settings the form shows</source>
        <translation>Das Stufen-Plugin, dessen Einstellungen das Formular zeigt</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="48"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="53"/>
        <source>No stage plugin is loaded</source>
        <translation>Kein Stufen-Plugin geladen</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="69"/>
        <source>Reset to Defaults</source>
        <translation>Auf Vorgaben zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/editor/stage_settings_widget.cpp" line="71"/>
        <source>Drop this plugin&apos;s settings saved in the project</source>
        <translation>Die im Projekt gespeicherten Einstellungen dieses Plugins verwerfen</translation>
    </message>
</context>
<context>
    <name>callipack::app::StyleWidget</name>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="31"/>
        <source>How the glyphs are drawn: the loaded style plugins</source>
        <translation>Wie die Glyphen gezeichnet werden: die geladenen Stil-Plugins</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="53"/>
        <source>Reset Letter Settings</source>
        <translation>Buchstabeneinstellungen zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="55"/>
        <source>Drop these letters&apos; own values: they follow Stage Settings › Style again</source>
        <translation>Die eigenen Werte dieser Buchstaben verwerfen: Sie folgen wieder Stufeneinstellungen › Stil</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="60"/>
        <source>Clear Guides</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="62"/>
        <source>Remove these letters&apos; guide curves</source>
        <translation>Die Führungskurven dieser Buchstaben entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="132"/>
        <source>%1 letters</source>
        <translation>%1 Buchstaben</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="190"/>
        <source>No guide curves (Guide tool, G)</source>
        <translation>Keine Führungskurven (Führung, G)</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="191"/>
        <source>1 guide curve</source>
        <translation>1 Führungskurve</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="191"/>
        <source>%1 guide curves</source>
        <translation>%1 Führungskurven</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="152"/>
        <source>No letters: type a word first.</source>
        <translation>Keine Buchstaben: zuerst ein Wort eingeben.</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="154"/>
        <source>All letters (select letters on the canvas to style only those)</source>
        <translation>Alle Buchstaben (Buchstaben auf der Zeichenfläche auswählen, um nur diese zu gestalten)</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="156"/>
        <source>Selected: %1</source>
        <translation>Ausgewählt: %1</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="175"/>
        <source>The style “%1” is not loaded; the letters draw as plain ink.</source>
        <translation>Der Stil „%1“ ist nicht geladen; die Buchstaben werden als einfache Tinte gezeichnet.</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="213"/>
        <source>Draw %1 with %2</source>
        <translation>%1 mit %2 zeichnen</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="251"/>
        <source>Set %1 of %2</source>
        <translation>%1 von %2 setzen</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="273"/>
        <source>Reset style settings of %1</source>
        <translation>Stileinstellungen von %1 zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/editor/style_widget.cpp" line="293"/>
        <source>Clear guide curves of %1</source>
        <translation>Führungskurven von %1 entfernen</translation>
    </message>
</context>
<context>
    <name>callipack::app::TypefaceListEditor</name>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="105"/>
        <source>Tried in this order; drag to reorder</source>
        <translation>In dieser Reihenfolge versucht; zum Umordnen ziehen</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="106"/>
        <source>&amp;Add…</source>
        <translation>&amp;Hinzufügen…</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="108"/>
        <source>&amp;Remove</source>
        <translation>&amp;Entfernen</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="110"/>
        <source>Move U&amp;p</source>
        <translation>Nach &amp;oben</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="111"/>
        <source>Move Do&amp;wn</source>
        <translation>Nach &amp;unten</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="112"/>
        <source>&amp;Paper&apos;s Four</source>
        <translation>&amp;Vier aus dem Artikel</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="114"/>
        <source>URW Bookman, Bitstream Vera Sans, Nimbus Mono PS and DejaVu Serif, bold (§3.4)</source>
        <translation>URW Bookman, Bitstream Vera Sans, Nimbus Mono PS und DejaVu Serif, fett (§3.4)</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="172"/>
        <source>Add at least one typeface.</source>
        <translation>Mindestens eine Schriftart hinzufügen.</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="176"/>
        <source>“%1” cannot be used: %2</source>
        <translation>„%1“ kann nicht verwendet werden: %2</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="201"/>
        <source>Add Typeface</source>
        <translation>Schriftart hinzufügen</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="217"/>
        <source>&amp;Family:</source>
        <translation>&amp;Familie:</translation>
    </message>
    <message>
        <location filename="../app/editor/preferences_dialog.cpp" line="218"/>
        <source>&amp;Style:</source>
        <translation>&amp;Schnitt:</translation>
    </message>
</context>
<context>
    <name>callipack::commands</name>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="46"/>
        <source>Open photo</source>
        <translation>Foto öffnen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="57"/>
        <source>Set container</source>
        <translation>Container setzen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="67"/>
        <source>Add foreground stroke</source>
        <translation>Pinselstrich auf dem Objekt hinzufügen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="68"/>
        <source>Add background stroke</source>
        <translation>Pinselstrich auf dem Hintergrund hinzufügen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="85"/>
        <source>Remove stroke</source>
        <translation>Pinselstrich entfernen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="106"/>
        <source>Change blur and threshold</source>
        <translation>Weichzeichnung und Schwellenwert ändern</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="125"/>
        <source>Set word to “%1”</source>
        <translation>Wort auf „%1“ setzen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="151"/>
        <source>Move letter ‘%1’</source>
        <translation>Buchstabe ‚%1‘ bewegen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="169"/>
        <source>Rotate letter ‘%1’</source>
        <translation>Buchstabe ‚%1‘ drehen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="187"/>
        <source>Scale letter ‘%1’</source>
        <translation>Buchstabe ‚%1‘ skalieren</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="199"/>
        <source>Add forced cluster</source>
        <translation>Erzwungenen Cluster hinzufügen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="200"/>
        <source>Add exclusion</source>
        <translation>Ausschluss hinzufügen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="218"/>
        <source>Remove forced cluster</source>
        <translation>Erzwungenen Cluster entfernen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="219"/>
        <source>Remove exclusion</source>
        <translation>Ausschluss entfernen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="240"/>
        <source>Edit subregion of ‘%1’</source>
        <translation>Teilbereich von ‚%1‘ bearbeiten</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="262"/>
        <source>Edit glyph of ‘%1’</source>
        <translation>Glyphe von ‚%1‘ bearbeiten</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="276"/>
        <source>Use %1 ‘%2’ for ‘%3’</source>
        <translation>%1 ‚%2‘ für ‚%3‘ verwenden</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="298"/>
        <source>Style ‘%1’ with %2</source>
        <translation>‚%1‘ mit %2 gestalten</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="317"/>
        <source>Set %1 of ‘%2’</source>
        <translation>%1 von ‚%2‘ setzen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="366"/>
        <source>Add guide curve to ‘%1’</source>
        <translation>Führungskurve zu ‚%1‘ hinzufügen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="386"/>
        <source>Remove guide curve from ‘%1’</source>
        <translation>Führungskurve von ‚%1‘ entfernen</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="409"/>
        <source>Change %1 settings</source>
        <translation>Einstellungen von %1 ändern</translation>
    </message>
    <message>
        <location filename="../core/src/commands/project_commands.cpp" line="421"/>
        <source>Change candidate typefaces</source>
        <translation>Kandidaten-Schriftarten ändern</translation>
    </message>
</context>
<context>
    <name>callipack::subdivide::LevelSetSubdivider</name>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="91"/>
        <source>Parameter %1 must be a number, not &quot;%2&quot;.</source>
        <translation>Der Parameter %1 muss eine Zahl sein, nicht „%2“.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="129"/>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="158"/>
        <source>The container is empty.</source>
        <translation>Der Container ist leer.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="132"/>
        <source>There are no letters to divide the container among.</source>
        <translation>Es gibt keine Buchstaben, auf die der Container aufgeteilt werden kann.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="134"/>
        <source>%1 seeds were given for %2 letters; every letter needs exactly one seed.</source>
        <translation>Für %2 Buchstaben wurden %1 Startpunkte angegeben; jeder Buchstabe braucht genau einen Startpunkt.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="139"/>
        <source>At most 65534 letters can be subdivided, not %1.</source>
        <translation>Höchstens 65534 Buchstaben lassen sich unterteilen, nicht %1.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="155"/>
        <source>Preparing the container</source>
        <translation>Container wird vorbereitet</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="160"/>
        <source>The exclusion curves cover the whole container.</source>
        <translation>Die Ausschlusskurven bedecken den ganzen Container.</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="163"/>
        <source>The container has room for at most %1 letters of the %2 given (%3 usable pixels; each letter needs about %4).</source>
        <translation>Der Container hat Platz für höchstens %1 der %2 angegebenen Buchstaben (%3 nutzbare Pixel; jeder Buchstabe braucht etwa %4).</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="177"/>
        <source>Letter %1 had no usable scale; it starts at 1 (a documented correction).</source>
        <translation>Buchstabe %1 hatte keine brauchbare Skalierung; er beginnt bei 1 (eine dokumentierte Korrektur).</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="188"/>
        <source>Letter %1&apos;s seed %2 is outside the container or inside an exclusion curve; it was moved to the nearest usable pixel %3 (a documented correction).</source>
        <translation>Der Startpunkt %2 von Buchstabe %1 liegt außerhalb des Containers oder in einer Ausschlusskurve; er wurde zum nächsten nutzbaren Pixel %3 verschoben (eine dokumentierte Korrektur).</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="192"/>
        <source>(not a number)</source>
        <translation>(keine Zahl)</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="200"/>
        <source>Growing clusters</source>
        <translation>Cluster wachsen</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="212"/>
        <source>Relaxation step %1 of at most %2</source>
        <translation>Relaxationsschritt %1 von höchstens %2</translation>
    </message>
    <message numerus="yes">
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="235"/>
        <source>%n container pixel(s) cannot be reached from any letter (a part of the container with no letter in it) and stay unassigned.</source>
        <translation>
            <numerusform>%n Container-Pixel ist von keinem Buchstaben aus erreichbar (ein Teil des Containers ohne Buchstaben) und bleibt unzugeordnet.</numerusform>
            <numerusform>%n Container-Pixel sind von keinem Buchstaben aus erreichbar (ein Teil des Containers ohne Buchstaben) und bleiben unzugeordnet.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="240"/>
        <source>Tracing subregions</source>
        <translation>Teilbereiche werden nachgezeichnet</translation>
    </message>
    <message>
        <location filename="../plugins/subdivide-levelset/levelset_subdivider.cpp" line="251"/>
        <source>Subdivided</source>
        <translation>Unterteilt</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/editor/main.cpp" line="35"/>
        <source>Calligraphic packing editor.</source>
        <translation>Editor für kalligrafische Packungen.</translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="39"/>
        <source>A project file to open.</source>
        <translation>Eine zu öffnende Projektdatei.</translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="44"/>
        <source>Save a picture of the window to &lt;file&gt; and quit.</source>
        <translation>Ein Bild des Fensters in &lt;file&gt; speichern und beenden.</translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="52"/>
        <source>Trigger these workflow actions in turn (comma-separated).</source>
        <translation>Diese Aktionen des Arbeitsablaufs nacheinander auslösen (durch Kommas getrennt).</translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="59"/>
        <source>Take the screenshot while the last stage runs.</source>
        <translation>Das Bildschirmfoto aufnehmen, während die letzte Stufe läuft.</translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="65"/>
        <source>Recover the newest unsaved work a crash left, without asking.</source>
        <translation>Die neueste nach einem Absturz ungespeicherte Arbeit ohne Rückfrage wiederherstellen.</translation>
    </message>
</context>
</TS>
