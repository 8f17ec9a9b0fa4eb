#pragma once
/// The catalogue of thesis figures as text (`bps-workbench --list-figures`): every figure that
/// is made, with its id, thesis numbers, title and where its runs come from, then the ones that
/// are not made and why. With --markdown, README's gallery section: a table of the thesis
/// figure, our picture (resources/gallery/ID.png), the command that makes it and the note,
/// then the figures not made. The markdown is English whatever the session's language: it is
/// compared with README.md by resources/gallery/make_gallery.sh --check.

#include <QString>

namespace bps::workbench {

/// One line per figure (translated), then the unmade ones.
QString FigureListText();
/// The lines between README's `<!-- gallery:begin -->` and `<!-- gallery:end -->` markers
/// (the markers not included), ending in a newline.
QString GalleryMarkdown();

}  // namespace bps::workbench
