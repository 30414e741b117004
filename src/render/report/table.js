// hbal's table pages (a study's points, hbal check's runs): a click on a header sorts by it,
// numbers as numbers; a second click reverses.
(function () {
  'use strict';
  const table = document.getElementById('points');
  if (!table) return;
  const body = table.tBodies[0];
  Array.from(table.tHead.rows[0].cells).forEach((header, column) => {
    header.classList.add('sortable');
    header.addEventListener('click', () => {
      const descending = header.dataset.order === 'ascending';
      header.dataset.order = descending ? 'descending' : 'ascending';
      const key = (row) => {
        const text = row.cells[column].textContent.trim();
        const number = Number(text);
        return text !== '' && Number.isFinite(number) ? number : text;
      };
      const rows = Array.from(body.rows);
      rows.sort((a, b) => {
        const p = key(a), q = key(b);
        const order = typeof p === typeof q ? (p < q ? -1 : p > q ? 1 : 0)
                                            : (typeof p === 'number' ? -1 : 1);
        return descending ? -order : order;
      });
      rows.forEach((row) => body.appendChild(row));
    });
  });
})();
