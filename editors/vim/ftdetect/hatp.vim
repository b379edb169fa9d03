" .hatp files are HATP/EHDA domains (docs/editors.md).
autocmd BufRead,BufNewFile *.hatp setfiletype hatp
