" Checks the Vim support in editors/vim (run by editor_test.cpp):
"
"   HATP_EDITORS_VIM=editors/vim HATP_PROGRAM=build/hatp HATP_VIM_FILE=x.hatp \
"   HATP_VIM_PROBES='1:1 3:5' HATP_VIM_OUT=out.json vim -Nu NONE -i NONE -es -S tests/lsp/vim_check.vim
"
" It loads the plugin as a user would (runtimepath, filetype plugin, syntax), opens the file,
" records the filetype and the syntax group at each probe (LINE:COL, 1-based), runs `:make`
" (compiler/hatp.vim: `hatp check --format gnu`) and records the quickfix list, as JSON.
let &runtimepath = $HATP_EDITORS_VIM . ',' . &runtimepath
let g:hatp_program = $HATP_PROGRAM
filetype plugin on
syntax on
execute 'edit ' . fnameescape($HATP_VIM_FILE)

let s:result = {'filetype': &filetype, 'compiler': get(b:, 'current_compiler', get(g:, 'current_compiler', '')),
      \ 'syntax': {}, 'quickfix': []}
for s:probe in split($HATP_VIM_PROBES)
  let [s:line, s:col] = split(s:probe, ':')
  let s:result.syntax[s:probe] = synIDattr(synID(str2nr(s:line), str2nr(s:col), 1), 'name')
endfor

silent make!
for s:entry in getqflist()
  call add(s:result.quickfix, {'lnum': s:entry.lnum, 'col': s:entry.col, 'type': s:entry.type,
        \ 'text': s:entry.text, 'valid': s:entry.valid, 'file': bufname(s:entry.bufnr)})
endfor

call writefile([json_encode(s:result)], $HATP_VIM_OUT)
qall!
