" `:make` checks the current .hatp file with `hatp check --format gnu`, whose lines
" (FILE:LINE:COL: error|warning|note: MESSAGE [CODE]) fill the quickfix list.
" Set g:hatp_program to use a hatp that is not on PATH.
if exists("current_compiler")
  finish
endif
let current_compiler = "hatp"

if exists(":CompilerSet") != 2
  command -nargs=* CompilerSet setlocal <args>
endif

execute 'CompilerSet makeprg=' . escape(get(g:, 'hatp_program', 'hatp'), ' \|"') . '\ check\ --format\ gnu\ %:S'
CompilerSet errorformat=%f:%l:%c:\ %trror:\ %m,%f:%l:%c:\ %tarning:\ %m,%f:%l:%c:\ %tote:\ %m
