" Buffer settings for .hatp domains: comments, and `:make` through `hatp check` (compiler/hatp.vim).
if exists("b:did_ftplugin")
  finish
endif
let b:did_ftplugin = 1

setlocal commentstring=//\ %s
setlocal comments=s1:/*,mb:*,ex:*/,:///,://
setlocal suffixesadd=.hatp
compiler hatp

let b:undo_ftplugin = "setlocal commentstring< comments< suffixesadd< makeprg< errorformat<"
