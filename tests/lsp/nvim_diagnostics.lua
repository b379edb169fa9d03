-- Drives Neovim's built-in LSP client against `hatp lsp` (run by editor_test.cpp):
--
--   HATP_LSP_PROGRAM=build/hatp HATP_NVIM_FILE=x.hatp HATP_NVIM_OUT=out.json \
--     nvim --headless --clean -u NONE -c 'luafile tests/lsp/nvim_diagnostics.lua'
--
-- It opens the file, starts the server the way docs/editors.md tells users to (vim.lsp.start on
-- Neovim 0.8+, vim.lsp.start_client + buf_attach_client on 0.7), waits for the diagnostics,
-- asks for a hover and completions at the position given in HATP_NVIM_HOVER ("line:col",
-- 0-based), stops the client, and writes what it received as JSON to HATP_NVIM_OUT. With
-- HATP_NVIM_ACTION ("line:col"), it also asks for the code actions there, applies the first one's
-- edit with Neovim's own workspace-edit code, and reports the titles and the edited line.
local program = os.getenv("HATP_LSP_PROGRAM")
local file = os.getenv("HATP_NVIM_FILE")
local out = os.getenv("HATP_NVIM_OUT")
local hover_at = os.getenv("HATP_NVIM_HOVER") or "0:0"
local action_at = os.getenv("HATP_NVIM_ACTION")

local result = { nvim = tostring(vim.version().major) .. "." .. tostring(vim.version().minor), errors = {} }
local function finish()
  vim.fn.writefile({ vim.fn.json_encode(result) }, out)
  vim.cmd("qall!")
end

local ok, err = pcall(function()
  vim.cmd("edit " .. vim.fn.fnameescape(file))
  vim.bo.filetype = "hatp"
  local bufnr = vim.api.nvim_get_current_buf()
  local config = { name = "hatp", cmd = { program, "lsp" }, root_dir = vim.fn.fnamemodify(file, ":p:h") }
  local client_id
  if vim.lsp.start then
    client_id = vim.lsp.start(config)
  else
    client_id = vim.lsp.start_client(config)
    vim.lsp.buf_attach_client(bufnr, client_id)
  end
  result.started = client_id ~= nil

  result.received = vim.wait(15000, function() return #vim.diagnostic.get(bufnr) > 0 end, 50)
  result.diagnostics = {}
  for _, d in ipairs(vim.diagnostic.get(bufnr)) do
    local lsp = d.user_data and d.user_data.lsp or {}
    table.insert(result.diagnostics, {
      lnum = d.lnum, col = d.col, end_lnum = d.end_lnum, end_col = d.end_col,
      severity = d.severity, message = d.message, code = d.code or lsp.code, source = d.source or lsp.source,
    })
  end

  local line, col = hover_at:match("(%d+):(%d+)")
  local params = { textDocument = { uri = vim.uri_from_bufnr(bufnr) },
                   position = { line = tonumber(line), character = tonumber(col) } }
  local hover = vim.lsp.buf_request_sync(bufnr, "textDocument/hover", params, 5000) or {}
  for _, response in pairs(hover) do
    if response.result and response.result.contents then result.hover = response.result.contents.value end
  end
  local completion = vim.lsp.buf_request_sync(bufnr, "textDocument/completion", params, 5000) or {}
  result.completion = {}
  for _, response in pairs(completion) do
    local items = response.result and (response.result.items or response.result) or {}
    for _, item in ipairs(items) do table.insert(result.completion, item.label) end
  end

  if action_at then
    local aline, acol = action_at:match("(%d+):(%d+)")
    local position = { line = tonumber(aline), character = tonumber(acol) }
    local action_params = { textDocument = { uri = vim.uri_from_bufnr(bufnr) },
                            range = { start = position, ["end"] = position },
                            context = { diagnostics = {} } }
    local responses = vim.lsp.buf_request_sync(bufnr, "textDocument/codeAction", action_params, 5000) or {}
    result.actions = {}
    local first
    for _, response in pairs(responses) do
      for _, action in ipairs(response.result or {}) do
        table.insert(result.actions, { title = action.title, kind = action.kind })
        first = first or action
      end
    end
    if first and first.edit then
      vim.lsp.util.apply_workspace_edit(first.edit, "utf-16")
      result.fixed_line = vim.api.nvim_buf_get_lines(bufnr, position.line, position.line + 1, false)[1]
    end
  end

  -- A clean stop: Neovim sends shutdown and exit, and the server process must go away.
  local client = vim.lsp.get_client_by_id(client_id)
  client.stop()
  result.stopped = vim.wait(5000, function() return client.is_stopped() end, 50)
end)
if not ok then table.insert(result.errors, tostring(err)) end
finish()
